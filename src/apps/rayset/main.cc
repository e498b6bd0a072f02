// rayset: one binary, one registered subcommand per file (see subcommands.h).
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"
#include "rayset/core/progress.h"

int main(int argc, char** argv) {
  CLI::App app("rayset: image-based rendering with raysets (Gong 2003)", "rayset");
  app.require_subcommand(1);
  app.set_version_flag("--version", "rayset 0.1.0");
  app.set_help_all_flag("--help-all", "Print help for every subcommand");
  app.failure_message([](const CLI::App*, const CLI::Error& e) { return std::string(e.what()); });

  rayset::cli::AddStereo(app);
  rayset::cli::AddInfo(app);
  rayset::cli::AddStereoEval(app);
  rayset::cli::AddMvs(app);
  rayset::cli::AddScene(app);
  rayset::cli::AddMorph(app);
  rayset::cli::AddMorphEval(app);

  rayset::Progress::SetEnabled(true);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "rayset: %s (see --help)\n", e.what());
    return 2;
  } catch (const rayset::InputError& e) {
    std::fprintf(stderr, "rayset: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rayset: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}

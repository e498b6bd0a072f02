#include "apps/rayset/app.h"

#include <algorithm>
#include <cstdio>
#include <exception>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"

namespace rayset::cli {

std::unique_ptr<CLI::App> MakeApp() {
  auto app = std::make_unique<CLI::App>("rayset: image-based rendering with raysets (Gong 2003)",
                                        "rayset");
  app->require_subcommand(1);
  app->set_version_flag("--version", "rayset 0.1.0");
  app->set_help_all_flag("--help-all", "Print help for every subcommand");
  app->failure_message([](const CLI::App*, const CLI::Error& e) { return std::string(e.what()); });

  AddDemo(*app);
  AddInfo(*app);
  AddScene(*app);
  AddStereo(*app);
  AddStereoEval(*app);
  AddMvs(*app);
  AddRender(*app);
  AddField(*app);
  AddVideo(*app);
  AddLightfield(*app);
  AddMosaic(*app);
  AddSpiral(*app);
  AddOccm(*app);
  AddMorph(*app);
  AddMorphEval(*app);
  return app;
}

int RunCommandLine(const std::vector<std::string>& args) {
  std::unique_ptr<CLI::App> app = MakeApp();
  // CLI11 takes a vector of arguments last-first.
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  OutputDirsOfCommand output_dirs;
  try {
    app->parse(reversed);
  } catch (const CLI::CallForHelp& e) {
    return app->exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app->exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app->exit(e);
  } catch (const CLI::ParseError& e) {
    output_dirs.Abandon();
    std::fprintf(stderr, "rayset: %s (see --help)\n", e.what());
    return 2;
  } catch (const InputError& e) {
    output_dirs.Abandon();
    std::fprintf(stderr, "rayset: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    output_dirs.Abandon();
    std::fprintf(stderr, "rayset: internal error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace rayset::cli

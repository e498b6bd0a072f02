// rayset: one binary; the subcommands are registered in app.cc, one file each.
#include <string>
#include <vector>

#include "apps/rayset/app.h"
#include "rayset/core/progress.h"

int main(int argc, char** argv) {
  rayset::Progress::SetEnabled(true);
  return rayset::cli::RunCommandLine(std::vector<std::string>(argv + 1, argv + argc));
}

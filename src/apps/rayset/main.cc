// rayset: one binary; the subcommands are registered in app.cc, one file each.
#include <csignal>
#include <string>
#include <vector>

#include <opencv2/core/utils/logger.hpp>

#include "apps/rayset/app.h"
#include "rayset/core/io/atomic_file.h"
#include "rayset/core/progress.h"

namespace {
// An interrupted command leaves no temporary of a half-written output behind; then it ends as
// the signal would have ended it.
void RemovePartialOutputsAndDie(int signal_number) {
  rayset::RemoveFilesInProgress();
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}
}  // namespace

int main(int argc, char** argv) {
  for (const int signal_number : {SIGINT, SIGTERM, SIGHUP})
    std::signal(signal_number, RemovePartialOutputsAndDie);
  // The contract is one line of ours for bad input: OpenCV's own log lines (a codec refusing a
  // file, a video backend failing to open) would come before it.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  rayset::Progress::SetEnabled(true);
  return rayset::cli::RunCommandLine(std::vector<std::string>(argv + 1, argv + argc));
}

// A command killed while it writes leaves no truncated file under an output's name (main.cc's
// signal handler and core/io/atomic_file.h).
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "apps/rayset/cli_test_util.h"
#include "rayset/core/error.h"
#include "rayset/raysets/rayset_file.h"

namespace rayset::cli {
namespace {

namespace fs = std::filesystem;

// Starts the built `rayset` with `args`, its output thrown away; returns its process id.
pid_t Start(const std::vector<std::string>& args) {
  std::vector<std::string> argv_strings = {RAYSET_BINARY};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& arg : argv_strings) argv.push_back(arg.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// Waits until some file in `dir` holds bytes, i.e. the command has begun to write its output;
// false when the command ended first.
bool WaitUntilWriting(pid_t pid, const std::string& dir) {
  while (true) {
    std::error_code error;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir, error))
      if (entry.is_regular_file(error) && entry.file_size(error) > 0) return true;
    if (waitpid(pid, nullptr, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
}

struct Outcome {
  bool caught_writing = false;  // the signal came while the output was being written
  bool killed_by_signal = false;
  std::vector<std::string> files;  // what the folder holds afterwards
};

// Builds a light slab of 1M samples (a 32 MB file) into a fresh folder and sends `signal_number`
// once the file's bytes begin to appear.
Outcome InterruptSlabBuild(const std::string& name, int signal_number) {
  const std::string dir = testing::FreshTempDir(name);
  const pid_t pid = Start({"lightfield", "build", "-o", dir + "/x.slab", "--uv-samples", "4",
                           "--st-samples", "256", "--no-shadows"});
  Outcome outcome;
  outcome.caught_writing = WaitUntilWriting(pid, dir);
  if (outcome.caught_writing) kill(pid, signal_number);
  int status = 0;
  waitpid(pid, &status, 0);
  outcome.killed_by_signal = WIFSIGNALED(status) && WTERMSIG(status) == signal_number;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir))
    outcome.files.push_back(entry.path().filename().string());
  // Under its own name the output is whole or absent.
  if (fs::exists(dir + "/x.slab")) {
    EXPECT_NO_THROW(raysets::ReadRaysetFile(dir + "/x.slab"));
  }
  return outcome;
}

// InterruptSlabBuild until the signal lands while the file is being written (the build may
// finish first on a fast machine): false when it never did in three tries.
bool InterruptedMidWrite(const std::string& name, int signal_number, Outcome* outcome) {
  for (int attempt = 0; attempt < 3; ++attempt) {
    *outcome = InterruptSlabBuild(name, signal_number);
    if (outcome->caught_writing && outcome->killed_by_signal) return true;
  }
  return false;
}

// SIGKILL cannot be caught: the hidden temporary stays, the output's name never holds a
// truncated file. (Before outputs were written under a temporary name, x.slab was left cut.)
TEST(MainTest, KilledMidWriteLeavesNoTruncatedOutput) {
  Outcome outcome;
  ASSERT_TRUE(InterruptedMidWrite("main_sigkill", SIGKILL, &outcome));
  for (const std::string& file : outcome.files)
    EXPECT_TRUE(file == "x.slab" || file.rfind(".x.partial-", 0) == 0) << file;
}

// SIGTERM (or SIGINT, SIGHUP) removes the temporary too: nothing is left but a whole output.
TEST(MainTest, TerminatedMidWriteLeavesNothingHalfWritten) {
  Outcome outcome;
  ASSERT_TRUE(InterruptedMidWrite("main_sigterm", SIGTERM, &outcome));
  for (const std::string& file : outcome.files) EXPECT_EQ(file, "x.slab");
}

}  // namespace
}  // namespace rayset::cli

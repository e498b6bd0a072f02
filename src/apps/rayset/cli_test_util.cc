#include "apps/rayset/cli_test_util.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace rayset::cli::testing {

CommandResult RunRayset(const std::string& args) {
  const std::string command = std::string(RAYSET_BINARY) + " " + args + " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

namespace {
// The folders this process made, removed when it ends.
struct TempDirs {
  std::vector<std::filesystem::path> made;
  ~TempDirs() {
    std::error_code ignored;
    for (const auto& dir : made) std::filesystem::remove_all(dir, ignored);
  }
};
}  // namespace

std::string FreshTempDir(const std::string& name) {
  // One folder per process: ctest -j runs the tests of one suite in parallel processes, each
  // setting up the suite's folder.
  static TempDirs dirs;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("rayset_cli_test_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  dirs.made.push_back(dir);
  return dir.string();
}

int CountLines(const std::string& text) {
  return int(std::count(text.begin(), text.end(), '\n')) +
         (!text.empty() && text.back() != '\n' ? 1 : 0);
}

void ExpectOneLineError(const CommandResult& result, const std::string& needle) {
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_EQ(CountLines(result.output), 1) << result.output;
  EXPECT_NE(result.output.find(needle), std::string::npos) << result.output;
}

void ExpectOneLineError(const std::string& args, const std::string& needle) {
  SCOPED_TRACE("rayset " + args);
  ExpectOneLineError(RunRayset(args), needle);
}

}  // namespace rayset::cli::testing

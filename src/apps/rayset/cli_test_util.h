#pragma once

#include <string>

namespace rayset::cli::testing {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs the built `rayset` binary with `args` (a shell-quoted string) and captures its output.
CommandResult RunRayset(const std::string& args);

// A fresh empty folder under the system temp directory for one test.
std::string FreshTempDir(const std::string& name);

// Number of lines in `text` (the contract: bad input gives one line).
int CountLines(const std::string& text);

// Expects the bad-input contract: exit code 2 and one line of output that contains `needle`.
void ExpectOneLineError(const CommandResult& result, const std::string& needle);

// Runs `args` and expects the bad-input contract of the overload above.
void ExpectOneLineError(const std::string& args, const std::string& needle);

}  // namespace rayset::cli::testing

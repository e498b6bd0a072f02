#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace rayset::cli {

// The whole command line: a fresh CLI::App with every subcommand registered.
std::unique_ptr<CLI::App> MakeApp();

// Parses and runs `args` (the arguments after the program name) on a fresh app, as `rayset`
// would: errors become one line on stderr; returns the exit code (0 done, 2 bad input,
// 1 internal failure). The demo runs its stages through this.
int RunCommandLine(const std::vector<std::string>& args);

}  // namespace rayset::cli

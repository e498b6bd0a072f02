#pragma once

#include <string>
#include <vector>

namespace rayset::cli {

// Throws InputError unless `output` is a different file from every path in `inputs` (the
// contract: never overwrite an input).
void CheckNotAnInput(const std::string& output, const std::vector<std::string>& inputs);

// Creates `dir` (and its parents) if needed; throws InputError when it exists as a file or
// cannot be made, or when it is one of `inputs`.
void PrepareOutputDir(const std::string& dir, const std::vector<std::string>& inputs = {});

// Joins a folder and a file name.
std::string JoinPath(const std::string& dir, const std::string& name);

}  // namespace rayset::cli

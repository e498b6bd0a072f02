#pragma once

#include <array>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "rayset/core/io/transforms.h"

namespace rayset::cli {

// "WxH" (or "WXH") of two positive decimal integers → {W, H}; throws InputError naming
// `option` unless the text is that and the size lies within CheckImageSize's limits
// (core/limits.h). The one parser of sizes on the command line.
std::array<int, 2> ParseSize(const std::string& text, const std::string& option);
// "COLSxROWS" → {COLS, ROWS} the same way, a grid of at most kMaxCameras cameras.
std::array<int, 2> ParseGrid(const std::string& text, const std::string& option);

// "A:B" → the half-open range [A, B) of items 0 … count − 1 (A left out: 0, B left out:
// count; "K" alone: [K, K + 1)); throws InputError naming `option` for a malformed range, an
// empty one, or one that runs past `count`. Ranges like 0:50 and 50:100 split a recording's
// time steps into jobs.
std::array<int, 2> ParseRange(const std::string& text, int count, const std::string& option);

// CLI11 validators of the same: --help names the form ("WxH", "COLSxROWS") and a bad value is
// refused, with ParseSize's / ParseGrid's message, while the command line is parsed.
CLI::Validator SizeValidator(const std::string& option);
CLI::Validator GridValidator(const std::string& option);

// Adds --mesh-up (x, y or z; default y): the up axis of a mesh file, as scene::LoadScene and
// scene::PlaceMesh take it (`(*mesh_up)[0]`).
CLI::Option* AddMeshUpOption(CLI::App* command, std::string* mesh_up);

// Adds --threads (0: one per core) to `command`, bounded by kMaxThreads (core/limits.h).
void AddThreadsOption(CLI::App* command, int* threads);
// Adds --frames (a camera path's or a sequence's, at least `minimum`) and --fps (of its video),
// bounded by kMaxFrames and kMaxFps (core/limits.h).
CLI::Option* AddFramesOption(CLI::App* command, int* frames, const std::string& help,
                             int minimum = 1);
CLI::Option* AddFpsOption(CLI::App* command, double* fps, const std::string& help);

// Throws InputError unless `output` is a different file from every path in `inputs` (the
// contract: never overwrite an input).
void CheckNotAnInput(const std::string& output, const std::vector<std::string>& inputs);

// Creates `dir` (and its parents) if needed; throws InputError when it exists as a file or
// cannot be made, or when it is one of `inputs`. The folders it makes are remembered, so that
// a command that fails leaves none of them behind empty (OutputDirsOfCommand).
void PrepareOutputDir(const std::string& dir, const std::vector<std::string>& inputs = {});

// The folders PrepareOutputDir makes while one command runs: those still empty when it fails
// are removed by Abandon() (RunCommandLine calls it), so that a failed command leaves no empty
// output folder behind.
class OutputDirsOfCommand {
 public:
  OutputDirsOfCommand();
  ~OutputDirsOfCommand();
  OutputDirsOfCommand(const OutputDirsOfCommand&) = delete;
  OutputDirsOfCommand& operator=(const OutputDirsOfCommand&) = delete;
  void Abandon();

 private:
  std::size_t first_;  // the folders made before this command are not its own
};

// `path` (a transforms.json read as `set`) and every file its frames name — images, masks,
// disparity maps: the files that no output of a command reading those cameras may replace.
std::vector<std::string> CameraSetFiles(const std::string& path, const CameraSet& set);

// Joins a folder and a file name.
std::string JoinPath(const std::string& dir, const std::string& name);

}  // namespace rayset::cli

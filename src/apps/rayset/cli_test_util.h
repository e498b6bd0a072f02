#pragma once

#include <string>
#include <vector>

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

// Expects the bad-input contract: exit code 2 and one line of output that contains `needle`
// (which must not be empty).
void ExpectOneLineError(const CommandResult& result, const std::string& needle);

// Runs `args` and expects the bad-input contract of the overload above.
void ExpectOneLineError(const std::string& args, const std::string& needle);

// Decodes the video at `video_path` and expects one frame per image of `frame_paths`, in order:
// each frame at least `min_psnr_db` from its image (the codec is lossy; small textured frames
// come out near 20 dB) and over 3 dB closer to it than to any other of the images.
void ExpectVideoOfFrames(const std::string& video_path, const std::vector<std::string>& frame_paths,
                         double min_psnr_db = 15);

}  // namespace rayset::cli::testing

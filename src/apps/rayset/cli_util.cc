#include "apps/rayset/cli_util.h"

#include <filesystem>
#include <system_error>

#include "rayset/core/error.h"

namespace rayset::cli {
namespace fs = std::filesystem;

namespace {
bool SamePath(const std::string& a, const std::string& b) {
  std::error_code error;
  if (fs::exists(a, error) && fs::exists(b, error)) return fs::equivalent(a, b, error);
  return fs::weakly_canonical(a, error) == fs::weakly_canonical(b, error);
}
}  // namespace

void CheckNotAnInput(const std::string& output, const std::vector<std::string>& inputs) {
  for (const std::string& input : inputs)
    CheckInput(!SamePath(output, input), "{}: output path is an input; refusing to overwrite it",
               output);
}

void PrepareOutputDir(const std::string& dir, const std::vector<std::string>& inputs) {
  CheckInput(!dir.empty(), "output folder is empty");
  for (const std::string& input : inputs)
    CheckInput(!SamePath(dir, input), "{}: output folder is an input; refusing to replace it", dir);
  std::error_code error;
  if (fs::exists(dir, error)) {
    CheckInput(fs::is_directory(dir, error), "{}: exists and is not a folder", dir);
    return;
  }
  fs::create_directories(dir, error);
  CheckInput(!error, "{}: cannot create folder ({})", dir, error.message());
}

std::string JoinPath(const std::string& dir, const std::string& name) {
  return (fs::path(dir) / name).string();
}

}  // namespace rayset::cli

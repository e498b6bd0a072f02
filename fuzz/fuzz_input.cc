#include "fuzz_input.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace rayset::fuzz {
namespace {

std::filesystem::path& InputFolder() {
  static std::filesystem::path folder;
  return folder;
}

void RemoveInputFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(InputFolder(), ignored);
}

}  // namespace

std::string WriteFuzzInput(const std::uint8_t* data, std::size_t size, const std::string& name) {
  std::filesystem::path& folder = InputFolder();
  if (folder.empty()) {
    folder = std::filesystem::temp_directory_path() / ("rayset_fuzz_" + std::to_string(getpid()));
    std::filesystem::create_directories(folder);
    std::atexit(RemoveInputFolder);
  }
  const std::string path = (folder / name).string();
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr || std::fwrite(data, 1, size, file) != size || std::fclose(file) != 0)
    std::abort();  // the harness, not the parser, failed
  return path;
}

Intrinsics SmallIntrinsics() {
  Intrinsics intrinsics;
  intrinsics.width = 64;
  intrinsics.height = 48;
  intrinsics.fx = intrinsics.fy = 50;
  intrinsics.cx = 32;
  intrinsics.cy = 24;
  return intrinsics;
}

}  // namespace rayset::fuzz

// ReadRig (capture/rig.h): a RIG.json beside the files its globs and videos name.
#include <filesystem>
#include <fstream>

#include "fuzz_input.h"
#include "rayset/capture/rig.h"

namespace {

// The files the seeds name (cam/*.png, boards/*.png, cam.mp4), made once in the input's folder.
// ReadRig only globs and checks that they exist, so their contents do not matter.
void MakeNamedFiles(const std::filesystem::path& folder) {
  static bool made = false;
  if (made) return;
  for (const char* name : {"cam/0001.png", "cam/0002.png", "boards/b.png", "cam.mp4"}) {
    std::filesystem::create_directories((folder / name).parent_path());
    std::ofstream(folder / name) << "x";
  }
  made = true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rayset::fuzz::ReadFuzzInput(data, size, "RIG.json", [](const std::string& path) {
    MakeNamedFiles(std::filesystem::path(path).parent_path());
    rayset::capture::ReadRig(path);
  });
}

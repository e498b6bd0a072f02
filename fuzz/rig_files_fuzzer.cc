// The capture steps' files read back against a rig (capture/rig_files.h): calibration.json,
// sync.json and rectification.json, each reader on the same bytes.
#include "fuzz_input.h"
#include "rayset/capture/rig_files.h"

namespace {

// A 2 × 2 rig; the files name its cells by `grid`.
rayset::capture::Rig TwoByTwoRig() {
  rayset::capture::Rig rig;
  rig.path = "RIG.json";
  rig.fps = 25;
  rig.spacing_m = {0.1, 0.1};
  rig.cols = rig.rows = 2;
  for (int row = 0; row < 2; ++row)
    for (int col = 0; col < 2; ++col) {
      rayset::capture::RigCamera camera;
      camera.grid = {col, row};
      camera.images_glob = "cam/*.png";
      rig.cameras.push_back(camera);
    }
  return rig;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const rayset::capture::Rig rig = TwoByTwoRig();
  return rayset::fuzz::ReadFuzzInput(data, size, "calibration.json", [](const std::string& path) {
    try {
      rayset::capture::ReadRigCalibration(path, rig);
    } catch (const rayset::InputError&) {
    }
    try {
      rayset::capture::ReadRigSync(path, rig);
    } catch (const rayset::InputError&) {
    }
    rayset::capture::ReadRigRectification(path, rig);
  });
}

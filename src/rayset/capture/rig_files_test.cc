#include "rayset/capture/rig_files.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "rayset/core/error.h"

namespace rayset::capture {
namespace {
namespace fs = std::filesystem;

// A 2 × 1 rig; the files name its cells by `grid`.
Rig TwoCameraRig() {
  Rig rig;
  rig.path = "RIG.json";
  rig.fps = 25;
  rig.cols = 2;
  rig.rows = 1;
  for (int col = 0; col < 2; ++col) {
    RigCamera camera;
    camera.grid = {col, 0};
    rig.cameras.push_back(camera);
  }
  return rig;
}

std::string Write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(testing::TempDir()) / "rig_files_test";
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

template <typename Read>
std::string ErrorOf(const Read& read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RigFiles, WrittenFilesReadBack) {
  const Rig rig = TwoCameraRig();
  RigCalibration calib;
  for (int i = 0; i < 2; ++i) {
    Intrinsics k;
    k.width = 64;
    k.height = 48;
    k.fx = k.fy = 50 + i;
    k.cx = 32;
    k.cy = 24;
    k.k1 = 0.01 * i;
    calib.intrinsics.push_back(k);
    calib.rms_px.push_back(0.1 * i);
  }
  const std::string calib_path = Write("calibration.json", "");
  WriteRigCalibration(calib_path, rig, calib);
  const RigCalibration calib_back = ReadRigCalibration(calib_path, rig);
  ASSERT_EQ(calib_back.intrinsics.size(), 2u);
  EXPECT_EQ(calib_back.intrinsics[1].width, 64);
  EXPECT_DOUBLE_EQ(calib_back.intrinsics[1].fx, 51);
  EXPECT_DOUBLE_EQ(calib_back.intrinsics[1].k1, 0.01);
  EXPECT_DOUBLE_EQ(calib_back.rms_px[1], 0.1);

  RigRectification rect;
  rect.method = "given";
  rect.rig_from_cam = {Eigen::Matrix3d::Identity(),
                       Eigen::Matrix3d(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()))};
  const std::string rect_path = Write("rectification.json", "");
  WriteRigRectification(rect_path, rig, rect);
  const RigRectification rect_back = ReadRigRectification(rect_path, rig);
  EXPECT_EQ(rect_back.method, "given");
  ASSERT_EQ(rect_back.rig_from_cam.size(), 2u);
  EXPECT_LT((rect_back.rig_from_cam[1] - rect.rig_from_cam[1]).norm(), 1e-12);
}

// Both were undefined behaviour: a side beyond int was converted before it was checked, and a
// camera without 'rotation' was looked up in a const JSON object (a heap-use-after-free under
// ASan, found by fuzz/rig_files_fuzzer.cc; its input is in the seed corpus, no_rotation.json).
TEST(RigFiles, HugeSidesAndMissingRotationsAreNamed) {
  const Rig rig = TwoCameraRig();
  const std::string camera =
      R"("h": 48, "fl_x": 50, "fl_y": 50, "cx": 32, "cy": 24, "k1": 0, "k2": 0, "p1": 0, "p2": 0)";
  const std::string calib_path =
      Write("huge.json", R"({"cameras": [{"grid": [0, 0], "w": 1e300, )" + camera +
                             R"(}, {"grid": [1, 0], "w": 64, )" + camera + "}]}");
  EXPECT_NE(ErrorOf([&] {
              ReadRigCalibration(calib_path, rig);
            }).find("grid [0,0]: 'w' must be a whole number of pixels in [1, 65536]"),
            std::string::npos)
      << ErrorOf([&] { ReadRigCalibration(calib_path, rig); });

  // A number beyond double's range escaped as nlohmann's out_of_range, not InputError.
  const std::string overflow_path =
      Write("overflow.json", R"({"cameras": [{"grid": [0, 1e999]}]})");
  EXPECT_NE(ErrorOf([&] { ReadRigSync(overflow_path, rig); }).find("malformed JSON"),
            std::string::npos);

  const std::string rect_path = Write("no_rotation.json", R"({"cameras": [{"grid": [0, 0]},
          {"grid": [1, 0], "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}]})");
  EXPECT_NE(ErrorOf([&] {
              ReadRigRectification(rect_path, rig);
            }).find("grid [0,0]: 'rotation' must be a 3x3 matrix"),
            std::string::npos)
      << ErrorOf([&] { ReadRigRectification(rect_path, rig); });
}

}  // namespace
}  // namespace rayset::capture

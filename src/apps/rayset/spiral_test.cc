#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "apps/rayset/cli_test_util.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/transforms.h"
#include "rayset/scene/default_scene.h"

namespace rayset::cli {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::CountLines;
using testing::ExpectOneLineError;
using testing::FreshTempDir;
using testing::RunRayset;

constexpr const char* kBunny = scene::kOpenCvDocBunnyPath;

// A small build shared by the tests: 8 photos of 48 px, 12 px/m box faces, k = 1/4.
const std::string& SmallSpiral() {
  static const std::string path = [] {
    const std::string dir = FreshTempDir("spiral_small");
    const std::string out = dir + "/bunny.spiral";
    const CommandResult result =
        RunRayset(std::string("spiral build ") + kBunny + " -o " + out +
                  " --k 1/4 --pixels-per-m 12 --photo-count 8 --photo-size 48");
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return out;
  }();
  return path;
}

void WriteCameras(const std::string& path, int count) {
  CameraSet set;
  set.base_dir = fs::path(path).parent_path().string();
  set.intrinsics.width = set.intrinsics.height = 40;
  set.intrinsics.fx = set.intrinsics.fy = 60;
  set.intrinsics.cx = set.intrinsics.cy = 20;
  for (int i = 0; i < count; ++i) {
    CameraFrame frame;
    frame.file_path = "unused.png";
    frame.camera = PinholeCamera(set.intrinsics, LookAt(Vec3(3 * std::cos(i), 3 * std::sin(i), 1.5),
                                                        Vec3(0, 0, 0.5), Vec3::UnitZ()));
    set.frames.push_back(frame);
  }
  WriteTransforms(path, set);
}

TEST(SpiralCliTest, BuildRenderAndInfo) {
  const std::string& spiral = SmallSpiral();
  ASSERT_TRUE(fs::exists(spiral));
  const std::string dir = FreshTempDir("spiral_render");
  WriteCameras(dir + "/cams.json", 2);
  for (const char* flag : {"", " --vi-only"}) {
    const CommandResult result = RunRayset("spiral render " + spiral + " --cameras " + dir +
                                           "/cams.json -o " + dir + "/out" + flag);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const ImageU8 image = ReadImageRgb(dir + "/out/0001.png");
    EXPECT_EQ(image.width(), 40);
    int lit = 0;
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 40; ++x) lit += image.at(x, y, 0) + image.at(x, y, 1) > 0;
    EXPECT_GT(lit, 20) << "the bunny is in view";
  }
  const CommandResult info = RunRayset("spiral info " + spiral);
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("texture 5:"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("directions"), std::string::npos);
}

// A scene of a shiny mesh and an analytic ball; the spiral textures take the mesh alone.
std::string WriteScene(const std::string& dir) {
  const std::string path = dir + "/scene.json";
  std::ofstream(path) << R"({"objects": [
      {"type": "mesh", "name": "bunny", "path": ")"
                      << kBunny << R"(", "material": {"specular": [0.4, 0.4, 0.4]}},
      {"type": "sphere", "name": "ball", "center": [3, 0, 0.3], "radius": 0.3}],
    "lights": [{"type": "point", "position": [2, -3, 3], "intensity": [30, 30, 30]}],
    "ambient": [0.1, 0.1, 0.1]})";
  return path;
}

TEST(SpiralCliTest, BuildsASceneObjectAndShowsHeldOutViewsBesideTheTruth) {
  const std::string dir = FreshTempDir("spiral_scene");
  const std::string scene = WriteScene(dir);
  // Perspective layered depth images from 3 m in front of the faces.
  const CommandResult build = RunRayset(
      "spiral build " + scene + " --object bunny -o " + dir +
      "/bunny.spiral --k 1/4 --pixels-per-m 24 --photo-count 12 --photo-size 64 --perspective 3");
  ASSERT_EQ(build.exit_code, 0) << build.output;
  const CommandResult eval = RunRayset("spiral eval " + dir + "/bunny.spiral " + scene +
                                       " --object bunny --views 2 --size 64 -o " + dir + "/eval");
  ASSERT_EQ(eval.exit_code, 0) << eval.output;
  EXPECT_NE(eval.output.find("mean of 2 views: silhouette IoU"), std::string::npos) << eval.output;
  EXPECT_NE(eval.output.find("PSNR over both masks"), std::string::npos) << eval.output;
  // The rendered object lies where the ray tracer sees it (the ball is not part of it).
  for (const char* view : {"00", "01"}) {
    const ImageU8 truth = ReadImageRgb(dir + "/eval/" + view + "_truth.png");
    const ImageU8 spiral = ReadImageRgb(dir + "/eval/" + view + "_spiral.png");
    ASSERT_TRUE(fs::exists(dir + "/eval/" + view + "_vi.png"));
    int both = 0, either = 0;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        const bool a = truth.at(x, y, 0) + truth.at(x, y, 1) + truth.at(x, y, 2) > 0;
        const bool b = spiral.at(x, y, 0) + spiral.at(x, y, 1) + spiral.at(x, y, 2) > 0;
        both += a && b;
        either += a || b;
      }
    EXPECT_GT(double(both) / either, 0.6) << view;
  }
}

TEST(SpiralCliTest, RejectsObjectsThatAreNotMeshes) {
  const std::string dir = FreshTempDir("spiral_scene_bad");
  const std::string scene = WriteScene(dir);
  ExpectOneLineError(RunRayset("spiral build " + scene + " --object ball -o " + dir + "/x.spiral"),
                     "not a mesh");
  ExpectOneLineError(
      RunRayset("spiral build " + scene + " --object teapot -o " + dir + "/x.spiral"), "no object");
  ExpectOneLineError(
      RunRayset(std::string("spiral build ") + kBunny + " --object bunny -o " + dir + "/x.spiral"),
      "mesh file");
  ExpectOneLineError(
      RunRayset(std::string("spiral build ") + kBunny + " --glossy -o " + dir + "/x.spiral"),
      "mesh file");
  ExpectOneLineError(
      RunRayset("spiral build " + scene + " --object bunny --matte -o " + dir + "/x.spiral"),
      "--matte applies to a mesh file");
  ExpectOneLineError(RunRayset("spiral build " + dir + "/missing.ply -o " + dir + "/x.spiral"),
                     "no such");
  ExpectOneLineError(RunRayset(std::string("spiral build ") + kBunny + " --perspective -1 -o " +
                               dir + "/x.spiral"),
                     "must be positive");
}

TEST(SpiralCliTest, RejectsKOutsideRange) {
  const std::string dir = FreshTempDir("spiral_k");
  ExpectOneLineError(
      RunRayset(std::string("spiral build ") + kBunny + " -o " + dir + "/x.spiral --k 0.3"),
      "k = 0.3");
  ExpectOneLineError(
      RunRayset(std::string("spiral build ") + kBunny + " -o " + dir + "/x.spiral --k 0"),
      "[1/256, 1/4]");
  // A k so small that its directions would not fit in memory is refused before any is made.
  ExpectOneLineError(
      RunRayset(std::string("spiral build ") + kBunny + " -o " + dir + "/x.spiral --k 1/1000000"),
      "k = 1e-06 must lie in [1/256, 1/4]");
  ExpectOneLineError(
      RunRayset(std::string("spiral build ") + kBunny + " -o " + dir + "/x.spiral --k abc"), "--k");
}

TEST(SpiralCliTest, RejectsRectanglesThatDoNotEncloseTheObject) {
  const std::string dir = FreshTempDir("spiral_rects");
  std::ofstream(dir + "/rects.json")
      << R"({"rectangles": [{"corners": [[-1,-1,0.5],[1,-1,0.5],[1,1,0.5],[-1,1,0.5]], "resolution": [8, 8]}]})";
  ExpectOneLineError(RunRayset(std::string("spiral build ") + kBunny + " -o " + dir +
                               "/x.spiral --rects " + dir + "/rects.json"),
                     "does not enclose the object");
}

TEST(SpiralCliTest, RejectsPhotosWithoutCameras) {
  const std::string dir = FreshTempDir("spiral_photos");
  std::ofstream(dir + "/photos.json")
      << R"({"w": 32, "h": 32, "fl_x": 30, "fl_y": 30, "frames": []})";
  ExpectOneLineError(RunRayset(std::string("spiral build ") + kBunny + " -o " + dir +
                               "/x.spiral --photos " + dir + "/photos.json"),
                     "frames");  // an empty camera set is refused by ReadTransforms
  std::ofstream(dir + "/photos2.json")
      << R"({"w": 32, "h": 32, "fl_x": 30, "fl_y": 30, "frames": [{"file_path": "a.png"}]})";
  ExpectOneLineError(std::string("spiral build ") + kBunny + " -o " + dir + "/x.spiral --photos " +
                         dir + "/photos2.json",
                     "no 'transform_matrix'");
}

TEST(SpiralCliTest, RejectsCorruptFilesAndNeverOverwritesInputs) {
  const std::string& spiral = SmallSpiral();
  const std::string dir = FreshTempDir("spiral_corrupt");
  std::ifstream in(spiral, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.resize(bytes.size() - 100);
  std::ofstream(dir + "/cut.spiral", std::ios::binary)
      .write(bytes.data(), std::streamsize(bytes.size()));
  ExpectOneLineError(RunRayset("spiral info " + dir + "/cut.spiral"), "truncated");
  std::ofstream(dir + "/foreign.spiral") << "P6 not a spiral file at all";
  ExpectOneLineError(RunRayset("spiral info " + dir + "/foreign.spiral"), "not a .spiral file");
  WriteCameras(dir + "/cams.json", 1);
  ExpectOneLineError(RunRayset("spiral render " + dir + "/cut.spiral --cameras " + dir +
                               "/cams.json -o " + dir + "/out"),
                     "truncated");
  ExpectOneLineError(RunRayset(std::string("spiral build ") + kBunny + " -o " + kBunny), "input");
}

// These ran on without end, or exited 1 (bad_alloc, "cannot create std::vector larger than
// max_size()") after all the photos had been traced.
TEST(SpiralCliTest, PhotosAndTextureSizesAreCheckedAgainstStatedLimits) {
  const std::string dir = FreshTempDir("spiral_limits");
  const std::string build = std::string("spiral build ") + kBunny + " -o " + dir + "/x.spiral";
  ExpectOneLineError(RunRayset(build + " --photo-count 1000000000"),
                     "--photo-count: Value 1000000000 not in range 1 to 1000");
  ExpectOneLineError(RunRayset(build + " --photo-size 1000000"),
                     "--photo-size: Value 1000000 not in range 1 to 65536");
  ExpectOneLineError(RunRayset(build + " --photo-count 1000 --photo-size 4096"),
                     "--photo-count 1000 photos of 4096x4096 px exceed the limit of 268435456 "
                     "pixels in all");
  ExpectOneLineError(RunRayset(build + " --pixels-per-m 1e9"),
                     "beyond the limit of 8192 px a side");
  EXPECT_FALSE(fs::exists(dir + "/x.spiral"));
}

}  // namespace
}  // namespace rayset::cli

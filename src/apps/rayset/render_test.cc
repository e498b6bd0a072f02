#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/rayset/cli_test_util.h"
#include "apps/rayset/cli_util.h"
#include "rayset/core/image_metrics.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/transforms.h"
#include "rayset/render/camera_field_views.h"
#include "rayset/render/synthetic_field.h"

namespace rayset::cli {
namespace {

namespace fs = std::filesystem;

class RenderCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::FreshTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    const render::CameraField field = render::MakeSyntheticField(
        render::SyntheticFieldScene::Layers(),
        render::PlanarGridCameras(3, 3, 0.5, render::SyntheticFieldIntrinsics(80)), true);
    field_ = render::WriteCameraField(field, JoinPath(dir_, "field"));
    // Two wanted cameras inside the grid, with their truth.
    CameraSet cams;
    cams.intrinsics = render::SyntheticFieldIntrinsics(80);
    for (const Vec3& centre : {Vec3(0.25, 0.25, 0), Vec3(0.6, 0.4, -0.5)}) {
      Isometry3 pose = Isometry3::Identity();
      pose.translation() = centre;
      CameraFrame frame;
      frame.camera = PinholeCamera(render::SyntheticFieldIntrinsics(80), pose);
      ImageF color, depth;
      render::SyntheticFieldScene::Layers().Render(frame.camera, &color, &depth);
      truth_.push_back(render::U8FromUnit(color));
      cams.frames.push_back(frame);
    }
    cams_ = JoinPath(dir_, "cams.json");
    WriteTransforms(cams_, cams);
  }
  std::string dir_, field_, cams_;
  std::vector<ImageU8> truth_;
};

TEST_F(RenderCliTest, CombinedRendersEveryWantedCamera) {
  const std::string out = JoinPath(dir_, "out");
  const auto result =
      testing::RunRayset("render " + field_ + " --cameras " + cams_ + " -o " + out + " --debug");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  for (int i = 0; i < 2; ++i) {
    const ImageU8 image = ReadImageRgb(JoinPath(out, "000" + std::to_string(i) + ".png"));
    // The second camera stands behind the support surface and sees the 80×60 references'
    // finest texture minified: a lower bound.
    EXPECT_GT(ImagePsnrDb(image, truth_[i]), i == 0 ? 30 : 25) << i;
    EXPECT_TRUE(fs::exists(JoinPath(out, "000" + std::to_string(i) + "_debug.png")));
  }
  EXPECT_NE(result.output.find("2 frames by combined"), std::string::npos) << result.output;
}

TEST_F(RenderCliTest, EveryMethodRuns) {
  for (const char* method : {"linear", "drlf", "sweep", "color", "disparity"}) {
    const std::string out = JoinPath(dir_, method);
    const auto result = testing::RunRayset("render " + field_ + " --cameras " + cams_ + " -o " +
                                           out + " --method " + method + " --focal-depth 7");
    ASSERT_EQ(result.exit_code, 0) << method << ": " << result.output;
    EXPECT_EQ(ReadImageRgb(JoinPath(out, "0001.png")).width(), 80);
  }
}

TEST_F(RenderCliTest, OrbitPathWritesFramesAndVideo) {
  const std::string out = JoinPath(dir_, "orbit");
  const auto result = testing::RunRayset("render " + field_ + " --path orbit --frames 4 -o " + out);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  std::vector<std::string> frames;
  for (const char* name : {"0000.png", "0001.png", "0002.png", "0003.png"})
    frames.push_back(JoinPath(out, name));
  testing::ExpectVideoOfFrames(JoinPath(out, "path.mp4"), frames);
}

// DESIGN.md: a field whose frames name no disparity maps gets them first, as `rayset mvs` would
// compute them; the views are nearly as good as from exact maps.
TEST_F(RenderCliTest, AFieldWithoutMapsGetsThemComputed) {
  nlohmann::json json = nlohmann::json::parse(std::ifstream(field_));
  for (auto& frame : json["frames"]) frame["rayset"].erase("disparity");
  const std::string no_maps = JoinPath(dir_, "field/no_maps.json");
  std::ofstream(no_maps) << json.dump();
  const std::string out = JoinPath(dir_, "computed");
  // These 80 × 60 views show the layers' textures as stripes a few pixels apart, which sparse
  // matching cannot tell from their neighbours (it gives 0–74 px): the range is given.
  const auto result = testing::RunRayset("render " + no_maps + " --cameras " + cams_ + " -o " +
                                         out + " --max-disp 8");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(
      result.output.find("no disparity maps: computed them as `rayset mvs` would (range 0–8 px"),
      std::string::npos)
      << result.output;
  EXPECT_GT(ImagePsnrDb(ReadImageRgb(JoinPath(out, "0000.png")), truth_[0]), 28);
}

// A cylindrical field without maps: `rayset render` computes them from rectified pairs, and
// `rayset mvs` writes them.
TEST_F(RenderCliTest, CylindricalFieldsGetDisparitiesToo) {
  const render::SyntheticFieldScene scene = render::SyntheticFieldScene::Object();
  const render::CameraField no_maps = render::MakeSyntheticField(
      scene,
      render::CylinderGridCameras(6, 2, 4.0, 50 * std::numbers::pi / 180, 0.5, true,
                                  render::SyntheticFieldIntrinsics(80)),
      false);
  const std::string field = render::WriteCameraField(no_maps, JoinPath(dir_, "cylinder"));
  CameraSet wanted;
  wanted.intrinsics = render::SyntheticFieldIntrinsics(80);
  CameraFrame frame;
  frame.camera = no_maps.Rayset().IdealCamera(2.5, 0.5);
  wanted.frames.push_back(frame);
  const std::string cams = JoinPath(dir_, "cylinder_cams.json");
  WriteTransforms(cams, wanted);
  const std::string out = JoinPath(dir_, "cylinder_out");
  const auto result = testing::RunRayset("render " + field + " --cameras " + cams + " -o " + out);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  ImageF color, depth;
  scene.Render(frame.camera, &color, &depth);
  // With the range from the data. Linear interpolation gives about 15 dB between these
  // cameras.
  EXPECT_NE(result.output.find("disparity range "), std::string::npos) << result.output;
  EXPECT_GT(ImagePsnrDb(ReadImageRgb(JoinPath(out, "0000.png")), render::U8FromUnit(color)), 25);

  const std::string mvs = JoinPath(dir_, "cylinder_mvs");
  const auto matched = testing::RunRayset("mvs " + field + " -o " + mvs);
  ASSERT_EQ(matched.exit_code, 0) << matched.output;
  EXPECT_TRUE(render::LoadCameraField(JoinPath(mvs, "transforms.json")).has_disparities());
}

TEST_F(RenderCliTest, BadInputGivesOneLine) {
  const std::string out = JoinPath(dir_, "bad");
  testing::ExpectOneLineError(
      "render " + JoinPath(dir_, "none.json") + " --cameras " + cams_ + " -o " + out,
      "no such file");
  testing::ExpectOneLineError(
      "render " + field_ + " --cameras " + cams_ + " -o " + out + " --method magic", "magic");
  testing::ExpectOneLineError("render " + field_ + " -o " + out, "exactly one of");
  testing::ExpectOneLineError(
      "render " + field_ + " --cameras " + cams_ + " -o " + out + " --threshold -1", "threshold");
  testing::ExpectOneLineError(
      "render " + field_ + " --cameras " + cams_ + " -o " + out + " --max-disp 12.5",
      "--max-disp 12.5: give a whole number of pixels or auto");
  testing::ExpectOneLineError(
      "render " + field_ + " --cameras " + cams_ + " -o " + out + " --min-disp -3",
      "--min-disp -3: a field's disparities are >= 0");
  testing::ExpectOneLineError(
      "render " + field_ + " --cameras " + cams_ + " -o " + out + " --min-disp 9 --max-disp 4",
      "the minimum exceeds the maximum");
  // Writing into the field's own folder would replace its image 0000.png.
  testing::ExpectOneLineError(
      "render " + field_ + " --cameras " + cams_ + " -o " + JoinPath(dir_, "field"),
      "refusing to overwrite");
  // A field whose frames name no disparity maps.
  nlohmann::json json = nlohmann::json::parse(std::ifstream(field_));
  for (auto& frame : json["frames"]) frame["rayset"].erase("disparity");
  const std::string no_maps = JoinPath(dir_, "field/no_maps.json");
  std::ofstream(no_maps) << json.dump();
  testing::ExpectOneLineError(
      "render " + no_maps + " --cameras " + cams_ + " -o " + out + " --no-compute", "rayset mvs");
  // Cameras that form no grid: one moved by half a step.
  json = nlohmann::json::parse(std::ifstream(field_));
  json["frames"][4]["transform_matrix"][1][3] = 0.75;
  const std::string off_grid = JoinPath(dir_, "field/off_grid.json");
  std::ofstream(off_grid) << json.dump();
  testing::ExpectOneLineError("render " + off_grid + " --cameras " + cams_ + " -o " + out,
                              "grid point");
}

// --fps 0 printed OpenCV's and GStreamer's lines and left the frames behind; a billion frames
// ran on without end.
TEST_F(RenderCliTest, PathFramesAndRateAreCheckedBeforeAnythingIsWritten) {
  const std::string out = JoinPath(dir_, "path");
  testing::ExpectOneLineError("render " + field_ + " --path orbit --fps 0 -o " + out,
                              "--fps: 0 must be a frame rate in (0, 1000]");
  testing::ExpectOneLineError("render " + field_ + " --path orbit --fps nan -o " + out,
                              "--fps: nan must be a frame rate in (0, 1000]");
  testing::ExpectOneLineError("render " + field_ + " --path orbit --frames 1000000000 -o " + out,
                              "--frames: Value 1000000000 not in range 1 to 10000");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace rayset::cli

#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/rayset/cli_test_util.h"
#include "rayset/capture/testing.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/transforms.h"

namespace rayset::cli {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

// RIG.json for a moving rig written by capture::testing::WriteMovingRig.
std::string WriteRigJson(const std::string& dir, const capture::testing::MovingRig& moving) {
  json cameras = json::array();
  for (const capture::RigCamera& c : moving.rig.cameras)
    cameras.push_back({{"images", c.images_glob},
                       {"grid", {c.grid[0], c.grid[1]}},
                       {"fl_x", moving.intrinsics.fx},
                       {"fl_y", moving.intrinsics.fy},
                       {"cx", moving.intrinsics.cx},
                       {"cy", moving.intrinsics.cy}});
  const std::string path = dir + "/rig.json";
  std::ofstream(path) << json({{"fps", moving.rig.fps},
                               {"spacing", {moving.rig.spacing_m[0], moving.rig.spacing_m[1]}},
                               {"cameras", cameras}})
                             .dump(2);
  return path;
}

json ReadJson(const std::string& path) {
  std::ifstream file(path);
  return json::parse(file);
}

TEST(VideoCliTest, InfoListsCamerasFramesAndTheCommonSpan) {
  const std::string dir = testing::FreshTempDir("video_info");
  capture::testing::MovingRig moving = capture::testing::WriteMovingRig(
      dir, 2, 1, capture::testing::CentredIntrinsics(160, 120, 140), 6, {0, 0});
  fs::remove(dir + "/c1_r0/0005.png");  // camera [1, 0] stops one frame early
  const std::string rig = WriteRigJson(dir, moving);
  const testing::CommandResult result = testing::RunRayset("video info " + rig);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("2 x 1 cameras, 30 fps, progressive"), std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("camera [1, 0]: " + dir + "/c1_r0/*.png, 5 frames of 160x120"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("common span: 5 pictures"), std::string::npos) << result.output;
}

TEST(VideoCliTest, BadRigsAreOneLineErrors) {
  const std::string dir = testing::FreshTempDir("video_bad");
  testing::ExpectOneLineError("video info " + dir + "/none.json", "cannot open the rig file");
  capture::testing::MovingRig moving = capture::testing::WriteMovingRig(
      dir, 2, 1, capture::testing::CentredIntrinsics(160, 120, 140), 3, {0, 0});
  const std::string rig = WriteRigJson(dir, moving);
  WriteImage(dir + "/c1_r0/0000.png", ImageU8(80, 60, 3));
  testing::ExpectOneLineError("video info " + rig,
                              "camera [1, 0]'s frames are 80x60 but camera [0, 0]'s are 160x120");
  std::ofstream(dir + "/c1_r0/0000.png") << "not a png";
  testing::ExpectOneLineError("video info " + rig, "0000.png");
}

// The whole capture chain on a moving 3x3 rig, and the field it writes read by `rayset mvs` and
// `rayset render` as they are.
TEST(VideoCliTest, FieldStepsAreCameraFieldsThatMvsAndRenderRead) {
  const std::string dir = testing::FreshTempDir("video_field");
  capture::testing::MovingRig moving = capture::testing::WriteMovingRig(
      dir, 3, 3, capture::testing::CentredIntrinsics(160, 120, 140), 40,
      std::vector<double>(9, 0.0));
  const std::string rig = WriteRigJson(dir, moving);
  const std::string out = dir + "/out";
  std::string events;
  for (const capture::RigCamera& c : moving.rig.cameras)
    events += fmt::format("{}{}x{}:0", events.empty() ? "" : ",", c.grid[0], c.grid[1]);
  const testing::CommandResult field = testing::RunRayset(
      "video field " + rig + " -o " + out + " --rectify matches --steps 3 --sync-event " + events);
  ASSERT_EQ(field.exit_code, 0) << field.output;
  for (const char* file : {"calibration.json", "rectification.json", "sync.json",
                           "field/steps.json", "field/0002/transforms.json"})
    EXPECT_TRUE(fs::exists(out + "/" + file)) << file << "\n" << field.output;
  EXPECT_NE(field.output.find("feature matches:"), std::string::npos) << field.output;
  const CameraSet set = ReadTransforms(out + "/field/0000/transforms.json");
  ASSERT_EQ(set.frames.size(), 9u);
  EXPECT_TRUE(set.frames[4].grid.has_value());
  EXPECT_NEAR((set.frames[4].camera.center() - Vec3(0.1, -0.1, 0)).norm(), 0, 1e-9);

  const testing::CommandResult mvs = testing::RunRayset(
      "mvs " + out + "/field/0000/transforms.json -o " + dir + "/mvs --max-disp 15");
  EXPECT_EQ(mvs.exit_code, 0) << mvs.output;
  std::ofstream(dir + "/cams.json")
      << json({{"frames",
                {{{"transform_matrix",
                   {{1, 0, 0, 0.05}, {0, 1, 0, -0.05}, {0, 0, 1, 0}, {0, 0, 0, 1}}}}}}})
             .dump();
  const testing::CommandResult render =
      testing::RunRayset("render " + out + "/field/0001/transforms.json --cameras " + dir +
                         "/cams.json -o " + dir + "/render --method linear");
  EXPECT_EQ(render.exit_code, 0) << render.output;
  EXPECT_TRUE(fs::exists(dir + "/render/0000.png")) << render.output;

  // A step reuses what OUT holds: rectify again is not needed for another field.
  const testing::CommandResult again =
      testing::RunRayset("video field " + rig + " -o " + out + " --time 0.5");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("using " + out + "/rectification.json"), std::string::npos)
      << again.output;
  EXPECT_NE(again.output.find("1 time steps"), std::string::npos) << again.output;
}

TEST(VideoCliTest, CalibrateFromOpenCvChessboards) {
  const std::string data = "/usr/share/doc/opencv-doc/examples/data";
  if (!fs::exists(data + "/left01.jpg")) GTEST_SKIP() << "opencv-doc missing";
  const std::string dir = testing::FreshTempDir("video_calibrate");
  std::ofstream(dir + "/rig.json")
      << json({{"fps", 25},
               {"spacing", {0.1, 0.1}},
               {"calibration",
                {{"images", data + "/left[0-9]*.jpg"},
                 {"board_inner_corners", {9, 6}},
                 {"square", 0.025}}},
               {"cameras",
                {{{"images", data + "/left0[1-3].jpg"}, {"grid", {0, 0}}},
                 {{"images", data + "/left0[4-6].jpg"}, {"grid", {1, 0}}}}}})
             .dump();
  const testing::CommandResult result =
      testing::RunRayset("video calibrate " + dir + "/rig.json -o " + dir + "/out");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("board found in 13 of 13 images"), std::string::npos)
      << result.output;
  const json calib = ReadJson(dir + "/out/calibration.json");
  ASSERT_EQ(calib["cameras"].size(), 2u);
  EXPECT_NEAR(calib["cameras"][1]["fl_x"].get<double>(), 535.9, 5.4);
  EXPECT_LT(calib["cameras"][1]["rms_px"].get<double>(), 0.5);
  EXPECT_EQ(calib["cameras"][1]["grid"], json({1, 0}));
}

TEST(VideoCliTest, SyncFromAnEventWritesOffsets) {
  const std::string dir = testing::FreshTempDir("video_event");
  capture::testing::MovingRig moving = capture::testing::WriteMovingRig(
      dir, 2, 1, capture::testing::CentredIntrinsics(160, 120, 140), 4, {0, 0});
  const std::string rig = WriteRigJson(dir, moving);
  const testing::CommandResult result =
      testing::RunRayset("video sync " + rig + " -o " + dir + "/out --sync-event 0x0:1,1x0:2");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const json sync = ReadJson(dir + "/out/sync.json");
  EXPECT_EQ(sync["method"], "event");
  EXPECT_NEAR(sync["cameras"][0]["offset_s"].get<double>(), 0.5 / 30, 1e-12);
  testing::ExpectOneLineError("video sync " + rig + " -o " + dir + "/out --sync-event 0x0:1",
                              "camera [1, 0] has no event");
}

}  // namespace
}  // namespace rayset::cli

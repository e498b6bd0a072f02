#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>

#include "apps/rayset/cli_test_util.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/transforms.h"
#include "rayset/core/io/wav.h"

namespace rayset::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::CommandResult;
using testing::ExpectOneLineError;
using testing::FreshTempDir;
using testing::RunRayset;

json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

TEST(SceneRigCliTest, WritesTheRigItsBoardsAudioAndTruth) {
  const std::string dir = FreshTempDir("scene_rig") + "/rig";
  const CommandResult result = RunRayset("scene rig -o " + dir +
                                         " --grid 3x2 --size 64x48 --frames 12 --fps 25 --boards 2 "
                                         "--supersampling 1 --spacing 0.12,0.09 --max-offset 1.5");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const json rig = ReadJson(dir + "/RIG.json");
  EXPECT_EQ(rig["fps"].get<double>(), 25);
  EXPECT_EQ(rig["spacing"][0].get<double>(), 0.12);
  EXPECT_EQ(rig["spacing"][1].get<double>(), 0.09);
  EXPECT_FALSE(rig.contains("interlaced"));
  EXPECT_EQ(rig["calibration"]["images"], "boards/*.png");
  EXPECT_EQ(rig["calibration"]["board_inner_corners"], json({8, 5}));
  ASSERT_EQ(rig["cameras"].size(), 6u);
  const json truth = ReadJson(dir + "/rig_truth.json");
  ASSERT_EQ(truth["cameras"].size(), 6u);
  double sum = 0;
  int clicks_heard = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    const json& camera = rig["cameras"][i];
    const json& true_camera = truth["cameras"][i];
    EXPECT_EQ(camera["grid"], true_camera["grid"]);
    EXPECT_EQ(camera["grid"], json({int(i % 3), int(i / 3)}));
    const std::string name = fmt::format("cam_{}_{}", i % 3, i / 3);
    EXPECT_EQ(camera["images"], name + "/*.png");
    for (int f = 0; f < 12; ++f)
      EXPECT_EQ(ReadImageRgb(fmt::format("{}/{}/{:04d}.png", dir, name, f)).width(), 64);
    EXPECT_FALSE(fs::exists(fmt::format("{}/{}/0012.png", dir, name)));
    const double offset = true_camera["offset_s"].get<double>();
    sum += offset;
    EXPECT_NEAR(true_camera["offset_frames"].get<double>(), 25 * offset, 1e-9);
    EXPECT_LE(true_camera["rotation_deg"].get<double>(), 2 + 1e-9);
    // The audio track starts with the camera: each click is heard offset_s early.
    const MonoAudio audio = ReadWav(dir + "/" + camera["audio"].get<std::string>());
    EXPECT_EQ(audio.samples.size(), std::size_t(48000 * 12 / 25));
    for (const json& event : truth["audio"]["events_s"]) {
      const double local_s = event.get<double>() - offset;
      if (local_s < 0.005 || local_s > 12 / 25.0 - 0.005) continue;
      const auto peak = std::size_t(std::lround(local_s * 48000));
      EXPECT_GT(std::abs(audio.samples[peak]), 0.5) << name << " at " << local_s;
      ++clicks_heard;
    }
  }
  EXPECT_NEAR(sum, 0, 1e-12);
  EXPECT_GT(clicks_heard, 0);
  EXPECT_NEAR(truth["intrinsics"]["fl_x"].get<double>(), 796.58 / 10, 1e-9);
  EXPECT_EQ(truth["intrinsics"]["k1"].get<double>(), -0.26722);
  ASSERT_EQ(truth["board"]["images"].size(), 2u);
  EXPECT_EQ(ReadImageRgb(dir + "/boards/01.png").height(), 48);
  // The cameras in the scene's world, for `rayset scene render`.
  const CameraSet cameras = ReadTransforms(dir + "/truth_cameras.json");
  ASSERT_EQ(cameras.frames.size(), 6u);
  EXPECT_EQ(cameras.intrinsics.k2, 0.36963);
}

TEST(SceneRigCliTest, WritesMp4VideosAndInterlacedFields) {
  const std::string dir = FreshTempDir("scene_rig_mp4") + "/rig";
  const CommandResult result =
      RunRayset("scene rig -o " + dir +
                " --grid 2x1 --size 64x48 --frames 4 --boards 0 --no-audio --supersampling 1 "
                "--format mp4 --interlace bottom-first --offsets 0.02,-0.02");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const json rig = ReadJson(dir + "/RIG.json");
  EXPECT_EQ(rig["interlaced"], "bottom-first");
  EXPECT_FALSE(rig.contains("calibration"));
  EXPECT_EQ(rig["cameras"][1]["video"], "cam_1_0.mp4");
  EXPECT_FALSE(rig["cameras"][1].contains("audio"));
  EXPECT_FALSE(fs::exists(dir + "/audio"));
  cv::VideoCapture video(dir + "/cam_1_0.mp4");
  ASSERT_TRUE(video.isOpened());
  int frames = 0;
  cv::Mat frame;
  while (video.read(frame)) {
    EXPECT_EQ(frame.cols, 64);
    ++frames;
  }
  EXPECT_EQ(frames, 4);
  const json truth = ReadJson(dir + "/rig_truth.json");
  EXPECT_EQ(truth["cameras"][0]["offset_s"].get<double>(), 0.02);
  EXPECT_EQ(truth["interlaced"], "bottom-first");
}

TEST(SceneRigCliTest, AFrameIsTheSceneRenderedAtItsTime) {
  const std::string dir = FreshTempDir("scene_rig_time");
  ASSERT_EQ(RunRayset("scene rig -o " + dir +
                      "/rig --grid 2x1 --size 48x36 --frames 3 --fps 20 "
                      "--boards 0 --no-audio --supersampling 1 --max-offset 0.4")
                .exit_code,
            0);
  const json truth = ReadJson(dir + "/rig/rig_truth.json");
  const double offset = truth["cameras"][1]["offset_s"].get<double>();
  // Frame 2 of camera (1, 0) was taken at 2 / fps + offset.
  const CommandResult result =
      RunRayset(fmt::format("scene render moving --supersampling 1 --cameras {}/rig/"
                            "truth_cameras.json -o {}/render --time {:.17g}",
                            dir, dir, 2 / 20.0 + offset));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const ImageU8 recorded = ReadImageRgb(dir + "/rig/cam_1_0/0002.png");
  const ImageU8 rendered = ReadImageRgb(dir + "/render/0001.png");
  const ImageU8 other = ReadImageRgb(dir + "/rig/cam_1_0/0000.png");
  int same = 0, same_as_other = 0;
  for (int y = 0; y < 36; ++y)
    for (int x = 0; x < 48; ++x)
      for (int c = 0; c < 3; ++c) {
        same += recorded.at(x, y, c) == rendered.at(x, y, c);
        same_as_other += other.at(x, y, c) == rendered.at(x, y, c);
      }
  EXPECT_EQ(same, 48 * 36 * 3);
  EXPECT_LT(same_as_other, 48 * 36 * 3);
}

TEST(SceneRigCliTest, BadOptionsAreOneLineAndExitCodeTwo) {
  const std::string dir = FreshTempDir("scene_rig_bad");
  ExpectOneLineError("scene rig -o " + dir + "/a --grid 1x1",
                     "rig grid 1x1 needs at least 2 cameras");
  ExpectOneLineError("scene rig -o " + dir + "/a --offsets 0.1,-0.1",
                     "2 offsets given for 9 cameras");
  ExpectOneLineError("scene rig -o " + dir + "/a --grid 2x1 --offsets 0.1,0.2",
                     "the offsets average 0.15 s; they must average 0");
  ExpectOneLineError("scene rig -o " + dir + "/a --offsets 0.1,x", "'x' is not a number");
  ExpectOneLineError("scene rig -o " + dir + "/a --spacing 0.1,-2", "--spacing '0.1,-2'");
  ExpectOneLineError("scene rig -o " + dir + "/a --max-rotation 45", "max rotation 45 deg");
  ExpectOneLineError("scene rig -o " + dir + "/a --fps 0", "fps 0 must lie in (0, 1000]");
  ExpectOneLineError("scene rig -o " + dir + "/a --interlace odd", "--interlace");
  ExpectOneLineError("scene rig -o " + dir + "/a --size 8x8", "image size 8x8");
  ExpectOneLineError("scene rig -o " + dir + "/a --size 64", "--size '64'");
  ExpectOneLineError("scene rig -o " + dir + "/a --board 0x5", "--board '0x5'");
  ExpectOneLineError("scene rig -o " + dir + "/a --supersampling 9",
                     "--supersampling: Value 9 not in range 1 to 8");
  ExpectOneLineError("scene rig -o " + dir + "/a --threads 100000",
                     "--threads: Value 100000 not in range 0 to 1024");
  ExpectOneLineError("scene rig " + dir + "/missing.json -o " + dir + "/a", "missing.json");
  EXPECT_FALSE(fs::exists(dir + "/a"));
  // An earlier rig is never written over.
  std::ofstream(dir + "/RIG.json") << "{}";
  ExpectOneLineError("scene rig -o " + dir, "exists and is not an empty folder");
  EXPECT_EQ(fs::file_size(dir + "/RIG.json"), 2u);
}

}  // namespace
}  // namespace rayset::cli

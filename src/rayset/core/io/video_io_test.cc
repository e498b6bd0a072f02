#include "rayset/core/io/video_io.h"

#include <cstdio>
#include <filesystem>
#include <functional>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "rayset/core/error.h"
#include "rayset/core/input_error_message.h"

namespace rayset {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("rayset_video_io_test_" + name)).string();
}

// Frame k: a flat colour that changes from frame to frame, with a white square that moves.
std::vector<ImageU8> TestFrames(int width, int height, int count) {
  std::vector<ImageU8> frames;
  for (int k = 0; k < count; ++k) {
    ImageU8 frame(width, height, 3);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const bool square = x >= 4 * k && x < 4 * k + 8 && y >= 8 && y < 16;
        frame.at(x, y, 0) = square ? 255 : std::uint8_t(20 + 20 * k);
        frame.at(x, y, 1) = square ? 255 : 120;
        frame.at(x, y, 2) = square ? 255 : std::uint8_t(200 - 15 * k);
      }
    frames.push_back(frame);
  }
  return frames;
}

struct Decoded {
  std::vector<cv::Mat> frames_rgb;
  std::string fourcc;
};

Decoded ReadBack(const std::string& path) {
  cv::VideoCapture video(path);
  EXPECT_TRUE(video.isOpened()) << path;
  Decoded decoded;
  const int tag = int(video.get(cv::CAP_PROP_FOURCC));
  for (int i = 0; i < 4; ++i) decoded.fourcc += char((tag >> (8 * i)) & 0xff);
  cv::Mat bgr;
  while (video.read(bgr)) {
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    decoded.frames_rgb.push_back(rgb);
  }
  return decoded;
}

TEST(VideoIoTest, WritesH264ThatDecodesToTheFrames) {
  const std::string path = TempPath("frames.mp4");
  const std::vector<ImageU8> frames = TestFrames(64, 48, 6);
  EXPECT_EQ(WriteMp4(path, frames, 10), "avc1");
  const Decoded decoded = ReadBack(path);
  EXPECT_EQ(decoded.fourcc, "avc1");
  ASSERT_EQ(decoded.frames_rgb.size(), frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    ASSERT_EQ(decoded.frames_rgb[k].size(), cv::Size(64, 48));
    EXPECT_GT(cv::PSNR(decoded.frames_rgb[k], ToMat(frames[k])), 30.0) << "frame " << k;
  }
}

TEST(VideoIoTest, OddSizesArePaddedByTheirLastRowAndColumn) {
  const std::string path = TempPath("odd.mp4");
  const std::vector<ImageU8> frames = TestFrames(63, 47, 3);
  WriteMp4(path, frames, 5);
  const Decoded decoded = ReadBack(path);
  ASSERT_EQ(decoded.frames_rgb.size(), 3u);
  ASSERT_EQ(decoded.frames_rgb[0].size(), cv::Size(64, 48));
  const cv::Rect inside(0, 0, 63, 47);
  EXPECT_GT(cv::PSNR(decoded.frames_rgb[2](inside), ToMat(frames[2])), 30.0);
}

// What headless Chromium saw of the video at `path` (tools/browser/video_plays.cjs): its
// media error, readyState, size, whether it played to the end, and the mean colour of the
// rectangle `rect` in the frames shown at `times_s`.
nlohmann::json PlayInChromium(const std::string& path, const cv::Rect& rect,
                              const std::vector<double>& times_s) {
  std::string command = fmt::format("node {} {} {},{},{},{}", RAYSET_VIDEO_PLAYS_SCRIPT, path,
                                    rect.x, rect.y, rect.width, rect.height);
  for (double t : times_s) command += fmt::format(" {}", t);
  std::FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string output;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    output.append(buffer, n);
  const int status = pclose(pipe);
  EXPECT_EQ(status, 0) << command << "\n"
                       << output << "(make test's set-up installs Debian's "
                       << "chromium and playwright-core: scripts/setup.sh)";
  return status == 0 ? nlohmann::json::parse(output) : nlohmann::json();
}

// Browsers refuse MPEG-4 Part 2 (MEDIA_ERR_SRC_NOT_SUPPORTED); the file must play and show the
// frames that were written, each at its time.
TEST(VideoIoTest, PlaysInChromiumShowingEachFrame) {
  const std::string path = TempPath("browser.mp4");
  const double fps = 8;
  const std::vector<ImageU8> frames = TestFrames(64, 48, 6);
  WriteMp4(path, frames, fps);
  const cv::Rect background(40, 30, 16, 10);  // clear of the moving square
  std::vector<double> times_s;
  for (std::size_t k = 0; k < frames.size(); ++k) times_s.push_back((k + 0.5) / fps);
  const nlohmann::json seen = PlayInChromium(path, background, times_s);
  ASSERT_TRUE(seen.is_object());
  EXPECT_TRUE(seen["error"].is_null()) << seen.dump();
  EXPECT_EQ(seen["readyState"], 4) << seen.dump();  // HAVE_ENOUGH_DATA
  EXPECT_EQ(seen["videoWidth"], 64);
  EXPECT_EQ(seen["videoHeight"], 48);
  EXPECT_NEAR(seen["duration"].get<double>(), frames.size() / fps, 0.5 / fps);
  EXPECT_TRUE(seen["ended"].get<bool>()) << seen.dump();
  ASSERT_EQ(seen["means"].size(), frames.size()) << seen.dump();
  for (std::size_t k = 0; k < frames.size(); ++k)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(seen["means"][k][c].get<double>(), frames[k].at(48, 35, c), 4.0)
          << "frame " << k << ", channel " << c;
}

TEST(VideoIoTest, RefusesWhatCannotBeAVideo) {
  const std::string path = TempPath("bad.mp4");
  EXPECT_EQ(InputErrorMessage([&] { WriteMp4(path, {}, 10); }), path + ": no frames to write");
  EXPECT_EQ(InputErrorMessage([&] { WriteMp4(path, TestFrames(8, 8, 2), 0); }),
            path + ": frame rate 0 must be positive");
  std::vector<ImageU8> mixed = TestFrames(8, 8, 1);
  mixed.push_back(ImageU8(8, 6, 3));
  EXPECT_EQ(InputErrorMessage([&] { WriteMp4(path, mixed, 10); }),
            path + ": frames must be non-empty RGB images of one size (8x8, got 8x6x3)");
  const std::string nowhere = TempPath("no_such_folder/x.mp4");
  EXPECT_NE(InputErrorMessage([&] {
              WriteMp4(nowhere, TestFrames(8, 8, 2), 10);
            }).find(nowhere + ": cannot write an MP4"),
            std::string::npos);
}

}  // namespace
}  // namespace rayset

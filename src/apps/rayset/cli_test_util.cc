#include "apps/rayset/cli_test_util.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "rayset/core/image_metrics.h"
#include "rayset/core/io/image_io.h"

namespace rayset::cli::testing {

CommandResult RunRayset(const std::string& args) {
  const std::string command = std::string(RAYSET_BINARY) + " " + args + " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

namespace {
// The folders this process made, removed when it ends.
struct TempDirs {
  std::vector<std::filesystem::path> made;
  ~TempDirs() {
    std::error_code ignored;
    for (const auto& dir : made) std::filesystem::remove_all(dir, ignored);
  }
};
}  // namespace

std::string FreshTempDir(const std::string& name) {
  // One folder per process: ctest -j runs the tests of one suite in parallel processes, each
  // setting up the suite's folder.
  static TempDirs dirs;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("rayset_cli_test_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  dirs.made.push_back(dir);
  return dir.string();
}

int CountLines(const std::string& text) {
  return int(std::count(text.begin(), text.end(), '\n')) +
         (!text.empty() && text.back() != '\n' ? 1 : 0);
}

void ExpectOneLineError(const CommandResult& result, const std::string& needle) {
  // An empty needle would accept any message.
  EXPECT_FALSE(needle.empty()) << "a bad-input test must name the message it expects";
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_EQ(CountLines(result.output), 1) << result.output;
  EXPECT_NE(result.output.find(needle), std::string::npos) << result.output;
}

void ExpectOneLineError(const std::string& args, const std::string& needle) {
  SCOPED_TRACE("rayset " + args);
  ExpectOneLineError(RunRayset(args), needle);
}

void ExpectVideoOfFrames(const std::string& video_path, const std::vector<std::string>& frame_paths,
                         double min_psnr_db) {
  SCOPED_TRACE(video_path);
  std::vector<ImageU8> images;
  for (const std::string& path : frame_paths) images.push_back(ReadImageRgb(path));
  cv::VideoCapture video(video_path);
  ASSERT_TRUE(video.isOpened()) << "cannot decode";
  std::size_t decoded = 0;
  for (cv::Mat bgr; video.read(bgr); ++decoded) {
    if (decoded >= images.size()) continue;
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    const ImageU8 frame = FromMat<std::uint8_t>(rgb);
    ASSERT_EQ(frame.width(), images[decoded].width()) << "frame " << decoded;
    ASSERT_EQ(frame.height(), images[decoded].height()) << "frame " << decoded;
    const double own_db = ImagePsnrDb(frame, images[decoded]);
    EXPECT_GE(own_db, min_psnr_db) << "frame " << decoded;
    for (std::size_t other = 0; other < images.size(); ++other) {
      if (other != decoded) {
        EXPECT_GT(own_db, ImagePsnrDb(frame, images[other]) + 3)
            << "frame " << decoded << " is not clearly its own image rather than " << other;
      }
    }
  }
  EXPECT_EQ(decoded, images.size());
}

}  // namespace rayset::cli::testing

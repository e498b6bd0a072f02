#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "apps/rayset/cli_test_util.h"
#include "apps/rayset/cli_util.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/pfm.h"

namespace rayset::cli {
namespace {

// A random-dot pair with disparity 6 everywhere (the right image is the left shifted by 6).
void WriteShiftedPair(const std::string& left_path, const std::string& right_path, int width,
                      int height) {
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> value(0, 255);
  ImageU8 texture(width + 6, height, 3), left(width, height, 3), right(width, height, 3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width + 6; ++x)
      for (int c = 0; c < 3; ++c) texture.at(x, y, c) = std::uint8_t(value(rng));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) {
        left.at(x, y, c) = texture.at(x, y, c);
        right.at(x, y, c) = texture.at(x + 6, y, c);
      }
  WriteImage(left_path, left);
  WriteImage(right_path, right);
}

class StereoCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = testing::FreshTempDir(std::string(info->test_suite_name()) + "_" + info->name());
    left_ = JoinPath(dir_, "left.png");
    right_ = JoinPath(dir_, "right.png");
    WriteShiftedPair(left_, right_, 64, 24);
  }
  std::string Pair() const { return left_ + " " + right_; }
  std::string dir_, left_, right_;
};

TEST_F(StereoCliTest, DenseModeRecoversTheShift) {
  const std::string out = JoinPath(dir_, "disp.pfm");
  const auto result = testing::RunRayset("stereo " + Pair() + " -o " + out +
                                         " --min-disp 0 --max-disp 15 --threads 2");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const ImageF disparity = ReadPfm(out);
  ASSERT_EQ(disparity.width(), 64);
  int correct = 0;
  for (int y = 0; y < 24; ++y)
    for (int x = 15; x < 64; ++x) correct += disparity.at(x, y) == 6.0f;
  EXPECT_GE(correct, 49 * 24 * 95 / 100);
}

TEST_F(StereoCliTest, UnambiguousModeLeavesInfinityAndWritesReliability) {
  const std::string out = JoinPath(dir_, "disp.pfm"), rel = JoinPath(dir_, "rel.pfm");
  const auto result = testing::RunRayset("stereo " + Pair() + " -o " + out +
                                         " --mode unambiguous --max-disp 15 --reliability " + rel);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const ImageF disparity = ReadPfm(out), reliability = ReadPfm(rel);
  int given = 0, wrong = 0, unknown = 0;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 64; ++x) {
      const float d = disparity.at(x, y);
      if (std::isinf(d)) {
        ++unknown;
        continue;
      }
      ++given;
      wrong += d != 6.0f;
      EXPECT_GE(reliability.at(x, y), 2.0f);
    }
  EXPECT_GT(unknown, 0);  // at least the first 6 columns have no match in the right image
  EXPECT_GE(given, 49 * 24 * 9 / 10);
  EXPECT_LE(wrong, given / 100);
}

// The dense mode's schedule defaults to one iteration at λ = 0, the unambiguous mode's to the
// thesis's three stages; either takes the schedule it is given.
TEST_F(StereoCliTest, EachModeHasItsOwnScheduleUnlessOneIsGiven) {
  const std::string out = JoinPath(dir_, "disp.pfm");
  const auto run = [&](const std::string& flags) {
    const auto result =
        testing::RunRayset("stereo " + Pair() + " -o " + out + " --max-disp 15 " + flags);
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return result.output;
  };
  const std::string dense = run("");
  EXPECT_NE(dense.find("stage lambda=0: 1 iterations"), std::string::npos) << dense;
  EXPECT_EQ(dense.find("stage lambda=1"), std::string::npos) << dense;
  const std::string unambiguous = run("--mode unambiguous");
  EXPECT_NE(unambiguous.find("stage lambda=2"), std::string::npos) << unambiguous;
  const std::string given = run("--lambdas 0,1,2 --max-iterations 2");
  EXPECT_NE(given.find("stage lambda=2"), std::string::npos) << given;
  EXPECT_EQ(given.find(" 3 iterations"), std::string::npos) << given;
  const std::string given_unambiguous = run("--mode unambiguous --lambdas 0");
  EXPECT_EQ(given_unambiguous.find("stage lambda=1"), std::string::npos) << given_unambiguous;
}

TEST_F(StereoCliTest, BadInputIsOneLineAndExitCodeTwo) {
  const std::string out = JoinPath(dir_, "disp.pfm");
  const std::string small = JoinPath(dir_, "small.png"), empty = JoinPath(dir_, "empty.png");
  WriteImage(small, ImageU8(32, 24, 3));
  std::ofstream(empty).close();
  // Each bad command and what its message must name.
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"stereo " + left_ + " " + small + " -o " + out, "32x24"},                // sizes differ
      {"stereo " + left_ + " " + empty + " -o " + out, "empty.png"},            // empty file
      {"stereo " + left_ + " " + JoinPath(dir_, "missing.png") + " -o " + out,  // missing
       "missing.png: no such file"},
      {"stereo " + Pair() + " -o " + out + " --min-disp 8 --max-disp 8", "8"},    // min >= max
      {"stereo " + Pair() + " -o " + out + " --min-disp 0 --max-disp 64", "64"},  // too wide
      {"stereo " + Pair() + " -o " + left_, "output path is an input"},           // overwrite input
      {"stereo " + Pair() + " -o " + out + " --mode fast", "fast not in {dense,unambiguous}"},
      {"stereo " + Pair() + " -o " + out + " --lambdas 0,-1", "-1"},  // negative λ
      {"stereo " + Pair(), "--output is required"},                   // no output
  };
  for (const auto& [args, needle] : bad) {
    testing::ExpectOneLineError(args, needle);
  }
  EXPECT_EQ(ReadImageRgb(left_).width(), 64);  // the input survived
}

// 100000 threads crashed the OpenMP runtime (SIGSEGV), 50000 made it print its own line.
TEST_F(StereoCliTest, ThreadCountIsBounded) {
  const std::string out = " -o " + JoinPath(dir_, "disp.pfm");
  for (const std::string threads : {"100000", "50000", "-1"})
    testing::ExpectOneLineError("stereo " + Pair() + out + " --threads " + threads,
                                "--threads: Value " + threads + " not in range 0 to 1024");
  EXPECT_FALSE(std::filesystem::exists(JoinPath(dir_, "disp.pfm")));
}

// A cut or damaged PNG made libpng print "libpng error: Read Error" before our line, and a cut
// JPEG was decoded without a word (libjpeg printing "Premature end of JPEG file").
TEST_F(StereoCliTest, DamagedImagesAreOneLineOfOurs) {
  const auto copy = [&](const std::string& from, const std::string& name, auto&& damage) {
    std::ifstream in(from, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    damage(bytes);
    const std::string path = JoinPath(dir_, name);
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  };
  const std::string jpeg = JoinPath(dir_, "left.jpg");
  WriteImage(jpeg, ReadImageRgb(left_));
  const auto halve = [](std::string& bytes) { bytes.resize(bytes.size() / 2); };
  const std::string out = " -o " + JoinPath(dir_, "disp.pfm");
  testing::ExpectOneLineError("stereo " + copy(left_, "cut.png", halve) + " " + right_ + out,
                              "cut.png: truncated PNG");
  testing::ExpectOneLineError(
      "stereo " + copy(left_, "flipped.png", [](std::string& bytes) { bytes[100] ^= 0x10; }) + " " +
          right_ + out,
      "flipped.png: corrupt PNG (chunk 'IDAT' fails its CRC)");
  testing::ExpectOneLineError("stereo " + copy(jpeg, "cut.jpg", halve) + " " + right_ + out,
                              "cut.jpg: truncated JPEG");
}

}  // namespace
}  // namespace rayset::cli

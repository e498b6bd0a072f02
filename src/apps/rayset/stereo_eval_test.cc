#include <filesystem>
#include <fstream>
#include <limits>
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

class StereoEvalCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = testing::FreshTempDir(std::string(info->test_suite_name()) + "_" + info->name());
    disp_ = JoinPath(dir_, "disp.pfm");
    gt_ = JoinPath(dir_, "gt.png");
    // Ground truth stored ×4 as Middlebury's PNGs are: 10 px everywhere but one unknown pixel.
    ImageU8 gt(4, 2, 1, 40);
    gt.at(3, 1) = 0;
    WriteImage(gt_, gt);
    // Of the 7 known pixels: 4 exact, 1 off by 1.5, 1 off by 3, 1 missing.
    ImageF disparity(4, 2, 1, 10.0f);
    disparity.at(0, 0) = 11.5f;
    disparity.at(1, 0) = 13.0f;
    disparity.at(2, 0) = std::numeric_limits<float>::infinity();
    WritePfm(disp_, disparity);
  }
  std::string dir_, disp_, gt_;
};

TEST_F(StereoEvalCliTest, PrintsTheScoresAndWritesImages) {
  const std::string out = JoinPath(dir_, "eval");
  const auto result = testing::RunRayset("stereo-eval " + disp_ + " " + gt_ + " --gt-scale 4 -o " +
                                         out + " --reliability " + disp_);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("density: 85.71%"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("error: 33.33%"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("bad-1: 42.86%"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("bad-2: 28.57%"), std::string::npos) << result.output;
  const ImageU8 bad = ReadImageRgb(JoinPath(out, "bad_pixels.png"));
  EXPECT_EQ(bad.at(1, 0, 0), 255);
  EXPECT_EQ(bad.at(1, 0, 1), 0);
  EXPECT_TRUE(std::filesystem::exists(JoinPath(out, "disparity.png")));
  EXPECT_TRUE(std::filesystem::exists(JoinPath(out, "reliability.png")));
}

TEST_F(StereoEvalCliTest, RegionStartsAtMinX) {
  const auto result =
      testing::RunRayset("stereo-eval " + disp_ + " " + gt_ + " --gt-scale 4 --min-x 2");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("known pixels: 3"), std::string::npos) << result.output;
}

// A header announcing 65536 x 65536 made stereo-eval allocate without bound (7.8 GB after 8 s).
TEST_F(StereoEvalCliTest, PfmHeadersAreCheckedAgainstTheLimitAndTheFileLength) {
  const auto pfm = [&](const std::string& name, const std::string& header) {
    const std::string path = JoinPath(dir_, name);
    std::ofstream(path, std::ios::binary) << header << std::string(100, '\0');
    return path;
  };
  testing::ExpectOneLineError("stereo-eval " + pfm("huge.pfm", "Pf\n65536 65536\n-1\n") + " " + gt_,
                              "huge.pfm: size 65536x65536 exceeds the limit of 268435456 pixels");
  testing::ExpectOneLineError(
      "stereo-eval " + pfm("short.pfm", "Pf\n8000 8000\n-1\n") + " " + gt_,
      "short.pfm: truncated PFM data (8000x8000x1 floats need 256000000 bytes, the file holds "
      "100)");
}

TEST_F(StereoEvalCliTest, BadInputIsOneLineAndExitCodeTwo) {
  const std::string wrong_size = JoinPath(dir_, "gt_big.png");
  WriteImage(wrong_size, ImageU8(5, 2, 1, 40));
  // Each bad command and what its message must name.
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"stereo-eval " + disp_ + " " + wrong_size, "5x2"},  // GT of the wrong size
      {"stereo-eval " + disp_ + " " + JoinPath(dir_, "missing.png"), "missing.png"},  // missing GT
      {"stereo-eval " + gt_ + " " + gt_, "not a PFM file"},                           // not a PFM
      {"stereo-eval " + disp_ + " " + gt_ + " --gt-scale 0", "--gt-scale"},           // bad scale
      {"stereo-eval " + disp_ + " " + gt_ + " --min-x 9", "9"},  // region outside
      {"stereo-eval " + disp_ + " " + gt_ + " -o " + gt_, "output folder is an input"},
  };
  for (const auto& [args, needle] : bad) {
    testing::ExpectOneLineError(args, needle);
  }
}

}  // namespace
}  // namespace rayset::cli

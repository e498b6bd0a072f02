#include <filesystem>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>

#include "apps/rayset/cli_test_util.h"
#include "apps/rayset/cli_util.h"
#include "rayset/core/image_metrics.h"
#include "rayset/core/io/image_io.h"

namespace rayset::cli {
namespace {

namespace fs = std::filesystem;

// The built-in scene's inputs and truth, written once by `rayset morph-eval`.
class MorphCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(testing::FreshTempDir("morph"));
    const testing::CommandResult result = testing::RunRayset("morph-eval -o " + *dir_);
    ASSERT_EQ(result.exit_code, 0) << result.output;
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string Path(const std::string& name) { return JoinPath(*dir_, name); }
  static std::string Inputs() { return Path("a.png") + " " + Path("b.png"); }
  static std::string Regions() { return " --regions " + Path("regions.json"); }

  // Writes the scene's regions after `edit` to a new file and returns its path.
  static std::string EditedRegions(const std::string& name,
                                   const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = nlohmann::json::parse(std::ifstream(Path("regions.json")));
    edit(j);
    const std::string path = Path(name);
    std::ofstream(path) << j.dump();
    return path;
  }

  static std::string* dir_;
};
std::string* MorphCliTest::dir_ = nullptr;

TEST_F(MorphCliTest, EvaluationPrintsAllThreeMethods) {
  const testing::CommandResult result = testing::RunRayset("morph-eval -o " + Path("eval2"));
  EXPECT_EQ(result.exit_code, 0);
  for (const char* name : {"layer", "feature", "dissolve"}) {
    EXPECT_NE(result.output.find(name), std::string::npos) << result.output;
    EXPECT_TRUE(fs::exists(Path(std::string("eval2/") + name + "_diff.png")));
  }
}

TEST_F(MorphCliTest, TracedEvaluationWritesThePicturesAndTheTable) {
  const std::string out = Path("traced");
  const testing::CommandResult result =
      testing::RunRayset("morph-eval --scene traced --width 64 -o " + out);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("64x48, traced scene"), std::string::npos) << result.output;
  for (const char* name : {"a", "b", "truth", "one_view_only", "a_layer0", "layer", "layer_diff",
                           "feature", "feature_diff", "dissolve", "dissolve_diff"})
    EXPECT_TRUE(fs::exists(JoinPath(out, std::string(name) + ".png"))) << name;
  EXPECT_TRUE(fs::exists(JoinPath(out, "psnr.txt")));
  EXPECT_EQ(ReadImageRgb(JoinPath(out, "truth.png")).width(), 64);
}

TEST_F(MorphCliTest, LayerMorphOfTheFilesMatchesTheTrueView) {
  const std::string out = Path("mid.png");
  const testing::CommandResult result =
      testing::RunRayset("morph " + Inputs() + Regions() + " --t 0.5 -o " + out);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_GT(ImagePsnrDb(ReadImageRgb(out), ReadImageRgb(Path("truth.png"))), 28.0);
  // The box does not turn, so vertex paths give the same in-between outlines.
  const std::string paths = Path("mid_paths.png");
  ASSERT_EQ(
      testing::RunRayset("morph " + Inputs() + Regions() + " --outline vertex-path -o " + paths)
          .exit_code,
      0);
  EXPECT_GT(ImagePsnrDb(ReadImageRgb(paths), ReadImageRgb(Path("truth.png"))), 28.0);
}

TEST_F(MorphCliTest, BaselinesAndLayerImages) {
  EXPECT_EQ(
      testing::RunRayset("morph " + Inputs() + " --method dissolve -o " + Path("d.png")).exit_code,
      0);
  EXPECT_EQ(
      testing::RunRayset("morph " + Inputs() + Regions() + " --method feature -o " + Path("f.png"))
          .exit_code,
      0);
  const testing::CommandResult result =
      testing::RunRayset("morph " + Inputs() + Regions() + " --t 0.2 -o " + Path("l.png") +
                         " --layers " + Path("layers"));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(fs::exists(Path("layers/a_1_background.png")));
  EXPECT_TRUE(fs::exists(Path("layers/b_0_box_support.png")));
}

TEST_F(MorphCliTest, SequenceWritesFramesAndAVideo) {
  const std::string out = Path("seq");
  const testing::CommandResult result =
      testing::RunRayset("morph " + Inputs() + Regions() + " --frames 3 -o " + out);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_GT(ImagePsnrDb(ReadImageRgb(JoinPath(out, "0000.png")), ReadImageRgb(Path("a.png"))),
            40.0);
  EXPECT_TRUE(fs::exists(JoinPath(out, "0002.png")));
  cv::VideoCapture video(JoinPath(out, "morph.mp4"));
  ASSERT_TRUE(video.isOpened()) << result.output;
  cv::Mat frame;
  int frames = 0, width = 0;
  while (video.read(frame)) {
    ++frames;
    width = frame.cols;
  }
  EXPECT_EQ(frames, 3);
  EXPECT_EQ(width, 192);
}

TEST_F(MorphCliTest, BadArguments) {
  testing::ExpectOneLineError("morph " + Inputs() + Regions() + " --t 1.5 -o " + Path("x.png"),
                              "t = 1.5 lies outside [0, 1]");
  testing::ExpectOneLineError("morph " + Inputs() + Regions() + " --t -0.1 -o " + Path("x.png"),
                              "outside [0, 1]");
  testing::ExpectOneLineError("morph " + Inputs() + " -o " + Path("x.png"), "needs --regions");
  testing::ExpectOneLineError("morph " + Inputs() + Regions() + " -o " + Path("a.png"),
                              "is an input");
  testing::ExpectOneLineError("morph " + Inputs() + Regions() + " --frames 1 -o " + Path("s"),
                              "--frames: Value 1 not in range 2 to 10000");
  testing::ExpectOneLineError(
      "morph " + Inputs() + Regions() + " --frames 3 --fps 0 -o " + Path("s"),
      "--fps: 0 must be a frame rate in (0, 1000]");
  testing::ExpectOneLineError(
      "morph " + Inputs() + Regions() + " --frames 3 --t 0.5 -o " + Path("s"), "excludes");
  testing::ExpectOneLineError(
      "morph " + Inputs() + Regions() + " --method warp -o " + Path("x.png"), "warp");
  testing::ExpectOneLineError(
      "morph " + Path("none.png") + " " + Path("b.png") + Regions() + " -o " + Path("x.png"),
      "none.png");
  testing::ExpectOneLineError(
      "morph " + Inputs() + Regions() + " --outline spline -o " + Path("x.png"), "spline");
  testing::ExpectOneLineError("morph-eval --scene nowhere -o " + Path("e"), "nowhere");
  testing::ExpectOneLineError("morph-eval --scene traced --width 8 -o " + Path("e"), "at least 16");
  testing::ExpectOneLineError("morph-eval --t 2 -o " + Path("e"), "outside [0, 1]");
}

TEST_F(MorphCliTest, ImagesOfDifferentSizes) {
  const std::string small = Path("small.png");
  WriteImage(small, ImageU8(20, 10, 3));
  testing::ExpectOneLineError(
      "morph " + Path("a.png") + " " + small + Regions() + " -o " + Path("x.png"), "is 20x10");
}

TEST_F(MorphCliTest, BadRegions) {
  const std::string counts = EditedRegions("counts.json", [](nlohmann::json& j) {
    j["layers"][0]["regions"][0]["b"].push_back({120, 120});
  });
  testing::ExpectOneLineError("morph " + Inputs() + " --regions " + counts + " -o " + Path("x.png"),
                              "4 vertices in A but 5 in B");
  const std::string crossing = EditedRegions("crossing.json", [](nlohmann::json& j) {
    std::swap(j["layers"][0]["regions"][0]["a"][1], j["layers"][0]["regions"][0]["a"][2]);
  });
  testing::ExpectOneLineError(
      "morph " + Inputs() + " --regions " + crossing + " -o " + Path("x.png"), "intersects itself");
  const std::string unknown = EditedRegions("unknown.json", [](nlohmann::json& j) {
    j["regions"] = {
        {{"layer", "sky"}, {"a", {{0, 0}, {5, 0}, {5, 5}}}, {"b", {{0, 0}, {5, 0}, {5, 5}}}}};
  });
  testing::ExpectOneLineError(
      "morph " + Inputs() + " --regions " + unknown + " -o " + Path("x.png"),
      "unknown layer 'sky'");
  const std::string malformed = Path("malformed.json");
  std::ofstream(malformed) << "{\"layers\": [";
  testing::ExpectOneLineError(
      "morph " + Inputs() + " --regions " + malformed + " -o " + Path("x.png"), "malformed JSON");
}

}  // namespace
}  // namespace rayset::cli

#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "apps/rayset/cli_test_util.h"
#include "apps/rayset/cli_util.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/transforms.h"
#include "rayset/render/camera_field_views.h"
#include "rayset/render/synthetic_field.h"

namespace rayset::cli {
namespace {

class FieldCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::FreshTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    const render::CameraField field = render::MakeSyntheticField(
        render::SyntheticFieldScene::Layers(),
        render::PlanarGridCameras(2, 2, 0.5, render::SyntheticFieldIntrinsics(64)), true);
    field_ = render::WriteCameraField(field, JoinPath(dir_, "field"));
    CameraSet cams;
    cams.intrinsics = render::SyntheticFieldIntrinsics(64);
    CameraFrame frame;
    Isometry3 pose = Isometry3::Identity();
    pose.translation() = Vec3(0.25, 0.25, 0);
    frame.camera = PinholeCamera(render::SyntheticFieldIntrinsics(64), pose);
    ImageF color, depth;
    render::SyntheticFieldScene::Layers().Render(frame.camera, &color, &depth);
    frame.image_path = JoinPath(dir_, "truth.png");
    WriteImage(frame.image_path, render::U8FromUnit(color));
    cams.frames.push_back(frame);
    cams_ = JoinPath(dir_, "cams.json");
    WriteTransforms(cams_, cams);
  }
  std::string dir_, field_, cams_;
};

TEST_F(FieldCliTest, EvalPrintsOneRowPerMethod) {
  const std::string out = JoinPath(dir_, "pictures");
  const auto result =
      testing::RunRayset("field eval " + field_ + " " + cams_ + " -o " + out + " --focal-levels 4");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  for (const char* method : {"linear", "drlf", "sweep", "color", "disparity", "combined"})
    EXPECT_NE(result.output.find(std::string("\n") + method + " "), std::string::npos)
        << method << "\n"
        << result.output;
  // Truth and six methods side by side.
  EXPECT_EQ(ReadImageRgb(JoinPath(out, "view0000.png")).width(), 7 * 64 + 6 * 4);
}

TEST_F(FieldCliTest, InfoReportsTheLayout) {
  const auto result = testing::RunRayset("field info " + field_);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("2 x 2 views"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("plane"), std::string::npos) << result.output;
}

TEST_F(FieldCliTest, BadInputGivesOneLine) {
  // Held-out cameras without images.
  CameraSet cams = ReadTransforms(cams_);
  cams.frames[0].image_path.clear();
  cams.frames[0].file_path.clear();
  const std::string no_images = JoinPath(dir_, "no_images.json");
  WriteTransforms(no_images, cams);
  // Each bad command and what its message must name.
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"field eval " + field_ + " " + no_images, "no_images.json"},
      {"field eval " + field_ + " nothere.json", "nothere.json"},
      {"field eval " + field_ + " " + cams_ + " --methods linear,magic", "magic"},
      {"field info " + JoinPath(dir_, "none.json"), "none.json"}};
  for (const auto& [args, needle] : bad) {
    testing::ExpectOneLineError(args, needle);
  }
}

}  // namespace
}  // namespace rayset::cli

#include "rayset/core/io/transforms.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset {
namespace {

std::string WriteFile(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "rayset_transforms_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

// A nerfstudio-style file: camera 0 at (1, 2, 3) with the identity rotation, i.e. looking along
// world −z with y up; frame 1 overrides the focal length; unknown keys everywhere.
constexpr const char* kNerfstudio = R"({
  "w": 64, "h": 48, "fl_x": 50, "cx": 32, "cy": 24, "camera_model": "OPENCV",
  "k1": -0.1, "k2": 0.01, "p1": 0, "p2": 0, "aabb_scale": 16, "comment": "ignored",
  "frames": [
    {"file_path": "images/a.png", "sharpness": 3, "mask_path": "masks/a.png",
     "transform_matrix": [[1,0,0,1],[0,1,0,2],[0,0,1,3],[0,0,0,1]]},
    {"file_path": "images/b.png", "fl_x": 80, "fl_y": 81, "time": 1.25,
     "transform_matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]],
     "rayset": {"grid": [1, 0], "disparity": "disp/b.pfm"}}
  ]})";

TEST(TransformsTest, ReadsNerfstudioConventionIntoOpenCv) {
  const std::string path = WriteFile("nerfstudio.json", kNerfstudio);
  const CameraSet set = ReadTransforms(path);
  ASSERT_EQ(set.frames.size(), 2u);
  const PinholeCamera& cam = set.frames[0].camera;
  EXPECT_EQ(cam.width(), 64);
  EXPECT_EQ(cam.intrinsics().fy, 50);  // fl_y defaults to fl_x
  EXPECT_EQ(cam.intrinsics().k1, -0.1);
  EXPECT_NEAR((cam.center() - Vec3(1, 2, 3)).norm(), 0, 1e-12);
  EXPECT_NEAR((cam.forward() - Vec3(0, 0, -1)).norm(), 0, 1e-12);
  EXPECT_EQ(set.frames[0].image_path,
            (std::filesystem::path(path).parent_path() / "images/a.png").string());
  EXPECT_EQ(set.frames[0].mask_path,
            (std::filesystem::path(path).parent_path() / "masks/a.png").string());
  EXPECT_TRUE(set.frames[1].mask_path.empty());
  EXPECT_FALSE(set.frames[0].time_s.has_value());
  EXPECT_EQ(set.frames[1].time_s, 1.25);
  EXPECT_EQ(set.frames[1].camera.intrinsics().fx, 80);
  EXPECT_EQ(set.frames[1].camera.intrinsics().fy, 81);
  ASSERT_TRUE(set.frames[1].grid.has_value());
  EXPECT_EQ((*set.frames[1].grid)[0], 1);
  EXPECT_NE(set.frames[1].disparity_path.find("disp/b.pfm"), std::string::npos);
  EXPECT_FALSE(set.field.has_value());
}

TEST(TransformsTest, WriteThenReadIsTheIdentity) {
  const CameraSet original = ReadTransforms(WriteFile("original.json", kNerfstudio));
  CameraSet with_field = original;
  with_field.field =
      FieldSurfaceSpec{FieldSurfaceSpec::Kind::kCylinder, Vec3(0, 1, 0), Vec3(0, 0, 2), 1.5, false};
  const std::string path = WriteFile("written.json", "");
  WriteTransforms(path, with_field);
  const CameraSet back = ReadTransforms(path);
  ASSERT_EQ(back.frames.size(), original.frames.size());
  for (std::size_t i = 0; i < back.frames.size(); ++i) {
    const PinholeCamera &a = original.frames[i].camera, &b = back.frames[i].camera;
    EXPECT_NEAR((a.world_from_cam().matrix() - b.world_from_cam().matrix()).norm(), 0, 1e-12);
    EXPECT_EQ(a.intrinsics().fx, b.intrinsics().fx);
    EXPECT_EQ(a.intrinsics().k2, b.intrinsics().k2);
    EXPECT_EQ(original.frames[i].image_path, back.frames[i].image_path);
    EXPECT_EQ(original.frames[i].disparity_path, back.frames[i].disparity_path);
    EXPECT_EQ(original.frames[i].mask_path, back.frames[i].mask_path);
    EXPECT_EQ(original.frames[i].time_s, back.frames[i].time_s);
  }
  ASSERT_TRUE(back.field.has_value());
  EXPECT_EQ(back.field->kind, FieldSurfaceSpec::Kind::kCylinder);
  EXPECT_FALSE(back.field->facing_inward);
  EXPECT_NEAR((back.field->axis_direction - Vec3(0, 0, 1)).norm(), 0, 1e-12);
  EXPECT_EQ(back.field->radius, 1.5);
}

TEST(TransformsTest, CameraAngleAndFallbackIntrinsics) {
  const std::string angle = WriteFile("angle.json", R"({"w": 100, "h": 50,
      "camera_angle_x": 1.5707963267948966,
      "frames": [{"transform_matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]})");
  EXPECT_NEAR(ReadTransforms(angle).frames[0].camera.intrinsics().fx, 50, 1e-9);

  const std::string cams = WriteFile("cams.json", R"({"frames": [
      {"transform_matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]})");
  EXPECT_THROW(ReadTransforms(cams), InputError);
  const Intrinsics field{.width = 32, .height = 16, .fx = 20, .fy = 20, .cx = 16, .cy = 8};
  EXPECT_EQ(ReadTransforms(cams, &field).frames[0].camera.intrinsics().fx, 20);
}

TEST(TransformsTest, BadFilesGiveErrorsNamingTheFile) {
  auto expect_error = [](const std::string& name, const std::string& text,
                         const std::string& what) {
    const std::string path = WriteFile(name, text);
    try {
      ReadTransforms(path);
      ADD_FAILURE() << name << " was accepted";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(path), std::string::npos) << message;
      EXPECT_NE(message.find(what), std::string::npos) << message;
    }
  };
  const std::string ok = R"("w": 4, "h": 4, "fl_x": 4,)";
  expect_error("malformed.json", "{\"frames\": [", "malformed JSON");
  expect_error("noframes.json", "{" + ok + " \"x\": 1}", "frames");
  expect_error("nomatrix.json", "{" + ok + R"( "frames": [{"file_path": "a.png"}]})",
               "transform_matrix");
  expect_error(
      "singular.json",
      "{" + ok + R"( "frames": [{"transform_matrix": [[1,0,0,0],[0,0,0,0],[0,0,1,0],[0,0,0,1]]}]})",
      "rigid");
  expect_error(
      "zerosize.json",
      R"({"w": 0, "h": 4, "fl_x": 4, "frames": [{"transform_matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]})",
      "size");
  expect_error(
      "badsurface.json",
      "{" + ok +
          R"( "rayset": {"surface": "sphere"}, "frames": [{"transform_matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]})",
      "sphere");
  expect_error(
      "badtime.json",
      "{" + ok +
          R"( "frames": [{"time": "soon", "transform_matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]})",
      "'time' must be a number of seconds");
  EXPECT_THROW(ReadTransforms("/nonexistent/transforms.json"), InputError);
}

}  // namespace
}  // namespace rayset

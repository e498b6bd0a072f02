#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "apps/rayset/cli_test_util.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/pfm.h"
#include "rayset/core/io/transforms.h"

namespace rayset::cli {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::CountLines;
using testing::ExpectOneLineError;
using testing::FreshTempDir;
using testing::RunRayset;

TEST(SceneCliTest, FieldWritesViewsDepthDisparityAndHeldOutCameras) {
  const std::string dir = FreshTempDir("scene_field");
  const CommandResult result =
      RunRayset("scene field -o " + dir + " --grid 3x2 --size 64x48 --focal 56 --spacing 0.2");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const CameraSet field = ReadTransforms(dir + "/transforms.json");
  ASSERT_EQ(field.frames.size(), 6u);
  ASSERT_TRUE(field.field.has_value());
  EXPECT_EQ(field.field->kind, FieldSurfaceSpec::Kind::kPlane);
  EXPECT_EQ(field.intrinsics.width, 64);
  const CameraFrame& frame = field.frames[4];
  ASSERT_TRUE(frame.grid.has_value());
  EXPECT_EQ((*frame.grid)[0], 1);
  EXPECT_EQ((*frame.grid)[1], 1);
  EXPECT_EQ(ReadImageRgb(frame.image_path).width(), 64);
  // d = f_px · baseline / z wherever the depth is known.
  const ImageF depth = ReadPfm(dir + "/0004_depth.pfm");
  const ImageF disparity = ReadPfm(frame.disparity_path);
  int known = 0;
  for (int y = 0; y < 48; ++y) {
    for (int x = 0; x < 64; ++x) {
      if (!std::isfinite(depth.at(x, y))) {
        EXPECT_TRUE(std::isinf(disparity.at(x, y)));
        continue;
      }
      ++known;
      EXPECT_NEAR(disparity.at(x, y), 56 * 0.2 / depth.at(x, y), 1e-4);
    }
  }
  EXPECT_GT(known, 64 * 40);
  const CameraSet heldout = ReadTransforms(dir + "/heldout/transforms.json");
  ASSERT_EQ(heldout.frames.size(), 2u);
  EXPECT_TRUE(fs::exists(dir + "/heldout/0001.png"));
  EXPECT_TRUE(fs::exists(dir + "/heldout/0001_depth.pfm"));
  // The mask of purely diffuse surfaces: the scene has glossy and matte objects, and nothing
  // is marked where nothing is hit.
  const ImageU8 mask = ReadImageGray(heldout.frames[1].mask_path);
  const ImageF heldout_depth = ReadPfm(dir + "/heldout/0001_depth.pfm");
  ASSERT_EQ(mask.width(), 64);
  int diffuse = 0, other = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      if (!std::isfinite(heldout_depth.at(x, y))) {
        EXPECT_EQ(mask.at(x, y), 0);
      }
      (mask.at(x, y) == 255 ? diffuse : other) += 1;
    }
  EXPECT_GT(diffuse, 64 * 48 / 10);
  EXPECT_GT(other, 0);
}

TEST(SceneCliTest, RenderReproducesTheFieldsViews) {
  const std::string dir = FreshTempDir("scene_render");
  ASSERT_EQ(
      RunRayset("scene field -o " + dir + "/field --grid 2x1 --size 40x30 --focal 35").exit_code,
      0);
  const CommandResult result = RunRayset("scene render default --cameras " + dir +
                                         "/field/transforms.json -o " + dir + "/render");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const ImageU8 field_view = ReadImageRgb(dir + "/field/0001.png");
  const ImageU8 rendered = ReadImageRgb(dir + "/render/0001.png");
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x)
      for (int c = 0; c < 3; ++c) ASSERT_EQ(field_view.at(x, y, c), rendered.at(x, y, c));
  EXPECT_TRUE(fs::exists(dir + "/render/0001_depth.pfm"));
}

TEST(SceneCliTest, CylindricalFieldDeclaresItsSurface) {
  const std::string dir = FreshTempDir("scene_cylinder");
  const CommandResult result = RunRayset("scene field default -o " + dir +
                                         " --cylinder --inward --grid 3x1 --size 32x24 "
                                         "--focal 28 --spacing 0.3");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const CameraSet field = ReadTransforms(dir + "/transforms.json");
  ASSERT_TRUE(field.field.has_value());
  EXPECT_EQ(field.field->kind, FieldSurfaceSpec::Kind::kCylinder);
  EXPECT_TRUE(field.field->facing_inward);
  EXPECT_NEAR(field.field->radius, 4, 1e-9);
}

TEST(SceneCliTest, RendersAMeshFile) {
  const std::string dir = FreshTempDir("scene_mesh");
  std::ofstream(dir + "/tri.obj") << "v -1 0 0\nv 1 0 0\nv 0 2 0\nf 1 2 3\n";
  const CommandResult result =
      RunRayset("scene field " + dir + "/tri.obj -o " + dir + "/out --grid 1x1 --size 32x24");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(fs::exists(dir + "/out/0000.png"));
}

// A 0.2 m cube centred on (5, −3, 2): --as-is puts the field's camera in front of it, in the
// file's coordinates, and renders nothing else (depth +inf off the cube: no floor, no wall).
TEST(SceneCliTest, AsIsRendersAMeshInItsOwnCoordinates) {
  const std::string dir = FreshTempDir("scene_as_is");
  std::ofstream obj(dir + "/cube.obj");
  for (int i = 0; i < 8; ++i)
    obj << "v " << 5 + ((i & 1) ? 0.1 : -0.1) << " " << -3 + ((i & 2) ? 0.1 : -0.1) << " "
        << 2 + ((i & 4) ? 0.1 : -0.1) << "\n";
  obj << "f 1 2 4 3\nf 5 7 8 6\nf 1 5 6 2\nf 3 4 8 7\nf 1 3 7 5\nf 2 6 8 4\n";
  obj.close();
  const CommandResult field = RunRayset("scene field " + dir + "/cube.obj --as-is -o " + dir +
                                        "/field --grid 1x1 --size 33x25 --focal 30");
  ASSERT_EQ(field.exit_code, 0) << field.output;
  // The scene's suggested distance for an extent e is 1.5 + 2.5 e = 2 m from the centre.
  const CameraSet cameras = ReadTransforms(dir + "/field/transforms.json");
  ASSERT_EQ(cameras.frames.size(), 1u);
  EXPECT_TRUE(cameras.frames[0].camera.center().isApprox(Vec3(5, -5, 2), 1e-6))
      << cameras.frames[0].camera.center().transpose();
  const CommandResult render = RunRayset("scene render " + dir + "/cube.obj --as-is --cameras " +
                                         dir + "/field/transforms.json -o " + dir + "/render");
  ASSERT_EQ(render.exit_code, 0) << render.output;
  const ImageF depth = ReadPfm(dir + "/render/0000_depth.pfm");
  EXPECT_NEAR(depth.at(16, 12), 1.9, 1e-6);
  EXPECT_TRUE(std::isinf(depth.at(0, 0)));
  EXPECT_TRUE(std::isinf(depth.at(16, 24)));
  // Staged, the same file is a 1 m cube on the floor: the same camera sees something else.
  const CommandResult staged = RunRayset("scene render " + dir + "/cube.obj --cameras " + dir +
                                         "/field/transforms.json -o " + dir + "/staged");
  ASSERT_EQ(staged.exit_code, 0) << staged.output;
  EXPECT_GT(std::abs(ReadPfm(dir + "/staged/0000_depth.pfm").at(16, 12) - 1.9), 0.5);
}

TEST(SceneCliTest, BadInputIsOneLineAndExitCodeTwo) {
  const std::string dir = FreshTempDir("scene_bad");
  ExpectOneLineError(RunRayset("scene render " + dir + "/missing.ply --cameras " + dir +
                               "/cams.json -o " + dir + "/out"),
                     "cams.json");
  std::ofstream(dir + "/cams.json") << "{\"frames\": [";
  ExpectOneLineError(
      RunRayset("scene render default --cameras " + dir + "/cams.json -o " + dir + "/out"),
      "cams.json");
  ASSERT_EQ(RunRayset("scene field -o " + dir + "/f --grid 1x1 --size 16x12").exit_code, 0);
  ExpectOneLineError(RunRayset("scene render " + dir + "/missing.ply --cameras " + dir +
                               "/f/transforms.json -o " + dir + "/out"),
                     "missing.ply");
  std::ofstream(dir + "/corrupt.ply") << "ply\nformat ascii 1.0\nelement vertex 1\nend_header\n";
  ExpectOneLineError(RunRayset("scene field " + dir + "/corrupt.ply -o " + dir + "/out"),
                     "corrupt.ply");
  ExpectOneLineError(RunRayset("scene field -o " + dir + "/out --grid 4by4"), "--grid");
  ExpectOneLineError(RunRayset("scene field -o " + dir + "/out --spacing -1"), "spacing");
  ExpectOneLineError(RunRayset("scene field -o " + dir + "/out --outward"), "--cylinder");
  ExpectOneLineError(RunRayset("scene field -o " + dir + "/out --mesh-up w"), "mesh-up");
  ExpectOneLineError(RunRayset("scene field -o " + dir + "/out --as-is"),
                     "showing a scene as is applies to mesh files, not to 'default'");
  ExpectOneLineError(
      RunRayset("scene field " + dir + "/corrupt.ply --as-is --mesh-up z -o " + dir + "/out"),
      "--mesh-up excludes --as-is");
  ExpectOneLineError(RunRayset("scene field -o " + dir + "/out --supersampling 0"),
                     "supersampling");
  // The output folder must not be an input.
  ExpectOneLineError(RunRayset("scene render default --cameras " + dir + "/f/transforms.json -o " +
                               dir + "/f/transforms.json"),
                     "transforms.json");
}

// Each of these exited 1 ("internal error: std::bad_alloc"), aborted on an Embree assertion,
// ran on without end, or wrapped round (--size 4294967297x1 rendered 1 x 1).
TEST(SceneCliTest, SizesCountsAndCoordinatesAreCheckedAgainstStatedLimits) {
  const std::string dir = FreshTempDir("scene_limits");
  const std::string out = " -o " + dir + "/out";
  ExpectOneLineError(RunRayset("scene field --grid 1x1 --size 4294967297x1" + out),
                     "--size '4294967297x1': 4294967297 is too large");
  ExpectOneLineError(RunRayset("scene field --grid 1x1 --size 20000x20000" + out),
                     "--size: size 20000x20000 exceeds the limit of 268435456 pixels");
  ExpectOneLineError(RunRayset("scene field --grid 1x1 --size 64x-48" + out),
                     "--size '64x-48' must look like 640x480");
  ExpectOneLineError(RunRayset("scene field --size 16x12 --grid 1000x1000" + out),
                     "--grid '1000x1000' exceeds the limit of 65536 cameras");
  ExpectOneLineError(RunRayset("scene field --grid 1x1 --size 16x12 --supersampling 100000" + out),
                     "--supersampling: Value 100000 not in range 1 to 16");
  ExpectOneLineError(RunRayset("scene field --grid 2x1 --size 16x12 --spacing 1e308" + out),
                     "lies beyond the limit of ±1e+06 m");
  ExpectOneLineError(RunRayset("scene field --grid 1x1 --size 16x12 --threads 100000" + out),
                     "--threads: Value 100000 not in range 0 to 1024");

  ASSERT_EQ(RunRayset("scene field -o " + dir + "/f --grid 1x1 --size 16x12").exit_code, 0);
  std::ofstream(dir + "/far.json")
      << R"({"objects": [{"type": "sphere", "center": [1e308, 0, 0], "radius": 1}]})";
  ExpectOneLineError(
      RunRayset("scene render " + dir + "/far.json --cameras " + dir + "/f/transforms.json" + out),
      "objects[0].center: 1e+308 lies beyond the limit of ±1e+06");
  // A camera 1e308 m away, a size that wraps an int, a number beyond double's range.
  const std::string matrix = "[[1,0,0,1e308],[0,1,0,0],[0,0,1,0],[0,0,0,1]]";
  std::ofstream(dir + "/far_camera.json")
      << R"({"w": 16, "h": 12, "fl_x": 10, "frames": [{"transform_matrix": )" << matrix << "}]}";
  ExpectOneLineError(RunRayset("scene render default --cameras " + dir + "/far_camera.json" + out),
                     "camera: centre (1e+308, 0, 0) lies beyond the limit of ±1e+06 m");
  const std::string identity = "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]";
  std::ofstream(dir + "/wide.json") << R"({"w": 4294967297, "h": 12, "fl_x": 10, "frames": [)"
                                    << R"({"transform_matrix": )" << identity << "}]}";
  ExpectOneLineError(RunRayset("scene render default --cameras " + dir + "/wide.json" + out),
                     "'w' must be a whole number of pixels in [1, 65536]");
  std::ofstream(dir + "/overflow.json") << R"({"w": 16, "h": 12, "fl_x": 1e999, "frames": [)"
                                        << R"({"transform_matrix": )" << identity << "}]}";
  ExpectOneLineError(RunRayset("scene render default --cameras " + dir + "/overflow.json" + out),
                     "overflow.json: malformed JSON");
  // None of these failures left the output folder behind (it was made before the input was
  // checked).
  EXPECT_FALSE(fs::exists(dir + "/out"));
}

// Rendering into the folder of the cameras' file overwrote the images that file names.
TEST(SceneCliTest, RefusesToRenderOverTheImagesOfItsCameras) {
  const std::string dir = FreshTempDir("scene_over_inputs");
  ASSERT_EQ(RunRayset("scene field -o " + dir + " --grid 2x1 --size 16x12").exit_code, 0);
  const auto before = fs::last_write_time(dir + "/0000.png");
  ExpectOneLineError(
      RunRayset("scene render default --cameras " + dir + "/transforms.json -o " + dir),
      "0000.png: output path is an input; refusing to overwrite it");
  EXPECT_EQ(fs::last_write_time(dir + "/0000.png"), before);
}

}  // namespace
}  // namespace rayset::cli

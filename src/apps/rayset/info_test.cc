#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "apps/rayset/cli_test_util.h"
#include "apps/rayset/cli_util.h"
#include "rayset/core/attributes.h"
#include "rayset/core/image.h"
#include "rayset/core/io/image_io.h"
#include "rayset/raysets/light_slab.h"
#include "rayset/raysets/occm_file.h"
#include "rayset/raysets/rayset_file.h"

namespace rayset::cli {
namespace {

bool Contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

std::string WriteSlab(const std::string& dir) {
  const raysets::LightSlab slab(
      {Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()}, {Vec3(0, 0, 1), Vec3::UnitX(), Vec3::UnitY()},
      Lattice({{"u", 2, 0, 1}, {"v", 2, 0, 1}, {"s", 3, 0, 1}, {"t", 3, 0, 1}}));
  AttributeStore attributes(slab.lattice().size());
  attributes.Add("color", 3, 0.5f);
  const std::string path = JoinPath(dir, "slab.rayset");
  raysets::WriteRaysetFile(path, slab, attributes);
  return path;
}

// A 4 x 8 x 5 OCCM (16-bit depth) about a cylinder of radius 0.5 m and height 2 m centred at
// (1, 2, 3), with 3 rays meeting the object.
std::string WriteOccm(const std::string& dir) {
  raysets::OccmCylinder cylinder;
  cylinder.radius_m = 0.5;
  cylinder.height_m = 2;
  cylinder.world_from_cylinder.translation() = Vec3(1, 2, 3);
  raysets::Occm occm(raysets::OccmRayset(cylinder, {4, 8, 5}), 16);
  occm.set_depth_code(0, 0, 0, 100);
  occm.set_depth_code(1, 2, 3, 200);
  occm.set_depth_code(3, 7, 4, 65535);
  occm.set_coverage(1, 2, 3, 60);
  const std::string path = JoinPath(dir, "object.occm");
  raysets::WriteOccm(path, occm);
  return path;
}

// Two frames side by side, looking along −z (OpenGL convention), optionally as a camera field.
std::string WriteTransforms(const std::string& dir, bool camera_field) {
  const std::string field =
      camera_field ? R"("rayset": {"type": "camera_field", "surface": "plane"},)" : "";
  const std::string grid0 = camera_field ? R"(, "rayset": {"grid": [0, 0]})" : "";
  const std::string grid1 = camera_field ? R"(, "rayset": {"grid": [1, 0]})" : "";
  const std::string path = JoinPath(dir, camera_field ? "field.json" : "cameras.json");
  std::ofstream(path) << R"({"w": 8, "h": 6, "fl_x": 10, "fl_y": 10, "cx": 4, "cy": 3, )" << field
                      << R"( "frames": [
      {"file_path": "a.png", "transform_matrix": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]])"
                      << grid0 << R"(},
      {"file_path": "b.png", "transform_matrix": [[1,0,0,0.1],[0,1,0,0],[0,0,1,0],[0,0,0,1]])"
                      << grid1 << "}]}";
  return path;
}

TEST(InfoTest, RaysetContainerIsA4dContinuousLightSlab) {
  const std::string dir = testing::FreshTempDir("info_container");
  const testing::CommandResult result = testing::RunRayset("info " + WriteSlab(dir));
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(Contains(result.output, "light_slab, 36 samples")) << result.output;
  EXPECT_TRUE(Contains(result.output, "dimension: 4D")) << result.output;
  EXPECT_TRUE(Contains(result.output, "continuity: continuous")) << result.output;
  EXPECT_TRUE(Contains(result.output, "plenoptic sampling")) << result.output;
  EXPECT_TRUE(Contains(result.output, "color (3)")) << result.output;
}

TEST(InfoTest, OccmFileShowsItsSizeDepthCodesAndCylinder) {
  const std::string dir = testing::FreshTempDir("info_occm");
  const testing::CommandResult result = testing::RunRayset("info " + WriteOccm(dir));
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(Contains(result.output, "4 mosaics x 8 angles x 5 rows = 160 rays")) << result.output;
  EXPECT_TRUE(Contains(result.output, "16-bit depth")) << result.output;
  EXPECT_TRUE(Contains(result.output, "radius 0.5 m, height 2 m, centre (1, 2, 3), axis (0, 0, 1)"))
      << result.output;
  EXPECT_TRUE(Contains(result.output, "angular 45 deg")) << result.output;
  EXPECT_TRUE(Contains(result.output, "rays meeting the object: 3 (1.9 %)")) << result.output;
  EXPECT_TRUE(Contains(result.output, "part of their cell (silhouette samples): 1"))
      << result.output;
  EXPECT_TRUE(Contains(result.output, "dimension: 3D")) << result.output;
  EXPECT_TRUE(Contains(result.output, "object centered concentric mosaics")) << result.output;
}

TEST(InfoTest, CorruptOrForeignOccmIsOneLineAndExitCodeTwo) {
  const std::string dir = testing::FreshTempDir("info_occm_bad");
  std::ifstream in(WriteOccm(dir), std::ios::binary);
  std::string bytes(std::istreambuf_iterator<char>(in), {});
  const std::string truncated = JoinPath(dir, "truncated.occm");
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() - 3);
  testing::ExpectOneLineError("info " + truncated, "truncated");
  bytes[bytes.size() - 20] ^= 0x5a;  // a depth code: only the checksum can tell
  const std::string corrupt = JoinPath(dir, "corrupt.occm");
  std::ofstream(corrupt, std::ios::binary) << bytes;
  testing::ExpectOneLineError("info " + corrupt, "checksum");
  const std::string foreign = JoinPath(dir, "foreign.occm");
  std::ofstream(foreign) << "ply\nformat ascii 1.0\n";
  testing::ExpectOneLineError("info " + foreign, "not an .occm file");
}

TEST(InfoTest, SingleImageIsA2dPerspectiveImage) {
  const std::string dir = testing::FreshTempDir("info_image");
  const std::string path = JoinPath(dir, "photo.png");
  WriteImage(path, ImageU8(12, 7, 3));
  const testing::CommandResult result = testing::RunRayset("info " + path);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(Contains(result.output, "12x7")) << result.output;
  EXPECT_TRUE(Contains(result.output, "dimension: 2D")) << result.output;
  EXPECT_TRUE(Contains(result.output, "planar image, single centre of projection"))
      << result.output;
  EXPECT_TRUE(Contains(result.output, "backward, forward")) << result.output;
}

TEST(InfoTest, TransformsWithoutBlockIsASetOfPerspectiveImages) {
  const std::string dir = testing::FreshTempDir("info_set");
  const testing::CommandResult result = testing::RunRayset("info " + WriteTransforms(dir, false));
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(Contains(result.output, "a set of 2 perspective images")) << result.output;
  EXPECT_TRUE(Contains(result.output, "continuity: discontinuous")) << result.output;
  EXPECT_TRUE(Contains(result.output, "scene morphing")) << result.output;
}

TEST(InfoTest, TransformsWithCameraFieldBlockIsA4dCameraField) {
  const std::string dir = testing::FreshTempDir("info_field");
  const testing::CommandResult result = testing::RunRayset("info " + WriteTransforms(dir, true));
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(Contains(result.output, "camera field of 2 cameras on a planar")) << result.output;
  EXPECT_TRUE(Contains(result.output, "grid 2x1")) << result.output;
  EXPECT_TRUE(Contains(result.output, "dimension: 4D")) << result.output;
  EXPECT_TRUE(Contains(result.output, "continuity: discontinuous")) << result.output;
  EXPECT_TRUE(Contains(result.output, "depth warping")) << result.output;
}

TEST(InfoTest, BadInputIsOneLineAndExitCodeTwo) {
  const std::string dir = testing::FreshTempDir("info_bad");
  testing::ExpectOneLineError("info " + JoinPath(dir, "missing.rayset"), "no such file");
  testing::ExpectOneLineError("info " + dir, "without a transforms.json");

  const std::string slab = WriteSlab(dir);
  std::ifstream in(slab, std::ios::binary);
  const std::string bytes(std::istreambuf_iterator<char>(in), {});
  const std::string truncated = JoinPath(dir, "truncated.rayset");
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() - 10);
  testing::ExpectOneLineError("info " + truncated, "truncated");

  const std::string foreign = JoinPath(dir, "notes.txt");
  std::ofstream(foreign) << "not an image\n";
  testing::ExpectOneLineError("info " + foreign, "not a rayset container");

  const std::string malformed = JoinPath(dir, "transforms.json");
  std::ofstream(malformed) << "{\"frames\": [";
  testing::ExpectOneLineError("info " + malformed, malformed);
  testing::ExpectOneLineError("info", "PATH");
}

}  // namespace
}  // namespace rayset::cli

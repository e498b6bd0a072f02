#include <filesystem>

#include <gtest/gtest.h>

#include "apps/rayset/cli_test_util.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/transforms.h"
#include "rayset/raysets/rayset_file.h"

namespace rayset::cli {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::CountLines;
using testing::ExpectOneLineError;
using testing::FreshTempDir;
using testing::RunRayset;

TEST(MosaicCliTest, BuildsAndRendersInsideTheCircle) {
  const std::string dir = FreshTempDir("mosaic");
  const std::string file = dir + "/small.cmos";
  const CommandResult build = RunRayset("mosaic build -o " + file +
                                        " --radial-samples 16 --angular-samples 360 "
                                        "--vertical-samples 48");
  ASSERT_EQ(build.exit_code, 0) << build.output;
  EXPECT_EQ(raysets::ReadRaysetFileInfo(file).rayset->type(), "concentric_mosaic");

  const CommandResult render =
      RunRayset("mosaic render " + file + " -o " + dir + "/out --size 40x30 --assumed-depth 3");
  ASSERT_EQ(render.exit_code, 0) << render.output;
  const ImageU8 image = ReadImageRgb(dir + "/out/0000.png");
  EXPECT_EQ(image.width(), 40);
  // The built-in scene fills the view: not all black.
  int lit = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) lit += image.at(x, y, 0) + image.at(x, y, 1) > 20;
  EXPECT_GT(lit, 600);

  // A camera outside the circle.
  CameraSet cams;
  cams.base_dir = dir;
  cams.intrinsics = {16, 12, 15, 15, 8, 6};
  CameraFrame frame;
  frame.camera =
      PinholeCamera(cams.intrinsics, LookAt(Vec3(2, -3, 0.8), Vec3(2, 0, 0.8), Vec3::UnitZ()));
  cams.frames.push_back(frame);
  WriteTransforms(dir + "/outside.json", cams);
  ExpectOneLineError(
      RunRayset("mosaic render " + file + " --cameras " + dir + "/outside.json -o " + dir + "/b"),
      "outside their circle");
  ExpectOneLineError(RunRayset("mosaic render " + dir + "/nothing.cmos -o " + dir + "/c"),
                     "nothing.cmos");
  ExpectOneLineError(RunRayset("mosaic build -o " + dir + "/x.cmos --radius -1"), "radius");
}

// The edits of 3.4 apply to concentric mosaics as to light slabs: ripple-h ripples the columns
// by height, gamma re-shades; a light slab's filter does not apply.
TEST(MosaicCliTest, RendersThroughDistortionAndReshadingFilters) {
  const std::string dir = FreshTempDir("mosaic_filters");
  const std::string file = dir + "/small.cmos";
  ASSERT_EQ(RunRayset("mosaic build -o " + file +
                      " --radial-samples 9 --angular-samples 180 --vertical-samples 24")
                .exit_code,
            0);
  const std::string render = "mosaic render " + file + " --size 32x24 -o " + dir;
  ASSERT_EQ(RunRayset(render + "/plain").exit_code, 0);
  const CommandResult edited =
      RunRayset(render + "/edited --filter ripple-h:k=0.2,lambda=2 --reshade gamma");
  ASSERT_EQ(edited.exit_code, 0) << edited.output;
  EXPECT_NE(edited.output.find("filter ripple-h"), std::string::npos) << edited.output;
  const ImageU8 a = ReadImageRgb(dir + "/plain/0000.png");
  const ImageU8 b = ReadImageRgb(dir + "/edited/0000.png");
  int differ = 0;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 32; ++x) differ += a.at(x, y, 1) != b.at(x, y, 1);
  EXPECT_GT(differ, 32 * 24 / 2);
  ExpectOneLineError(RunRayset(render + "/bad --filter wide-angle"),
                     "does not apply to a 3D rayset");
  ExpectOneLineError(RunRayset(render + "/bad --reshade sepia"), "unknown re-shading filter");
}

TEST(MosaicCliTest, RefusesALightSlab) {
  const std::string dir = FreshTempDir("mosaic_slab");
  ASSERT_EQ(
      RunRayset("lightfield build -o " + dir + "/s.slab --uv-samples 2 --st-samples 8").exit_code,
      0);
  ExpectOneLineError(RunRayset("mosaic render " + dir + "/s.slab -o " + dir + "/out"),
                     "not concentric mosaics");
}

// These exited 1 ("internal error: std::bad_alloc").
TEST(MosaicCliTest, SamplesAndSizesAreCheckedAgainstStatedLimits) {
  const std::string dir = FreshTempDir("mosaic_limits");
  ExpectOneLineError(RunRayset("mosaic build -o " + dir +
                               "/x.cm --radial-samples 100000 "
                               "--angular-samples 100000 --vertical-samples 100000"),
                     "exceeds the limit of 2^40 samples");
  ExpectOneLineError(
      RunRayset("mosaic render " + dir + "/x.cm -o " + dir + "/views --size 100000x100000"),
      "--size: size 100000x100000 exceeds the limit of 65536 px a side");
  EXPECT_FALSE(fs::exists(dir + "/views"));
}

}  // namespace
}  // namespace rayset::cli

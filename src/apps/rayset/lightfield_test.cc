#include <filesystem>
#include <fstream>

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

// A small slab of the built-in scene, built once for the tests of this file.
const std::string& SmallSlab() {
  static const std::string path = [] {
    const std::string dir = FreshTempDir("lightfield_slab");
    const std::string slab = dir + "/small.slab";
    const CommandResult result =
        RunRayset("lightfield build -o " + slab + " --uv-samples 4 --st-samples 32 --normals");
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return slab;
  }();
  return path;
}

double MeanAbsDifference(const ImageU8& a, const ImageU8& b) {
  double sum = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      for (int k = 0; k < 3; ++k) sum += std::abs(int(a.at(x, y, k)) - int(b.at(x, y, k)));
  return sum / (3.0 * a.width() * a.height());
}

TEST(LightfieldCliTest, BuildWritesALightSlabWithColourDepthAndNormals) {
  const raysets::RaysetFileInfo info = raysets::ReadRaysetFileInfo(SmallSlab());
  EXPECT_EQ(info.rayset->type(), "light_slab");
  EXPECT_EQ(info.num_samples, 4 * 4 * 32 * 32);
  ASSERT_EQ(info.channels.size(), 3u);
  EXPECT_EQ(info.channels[0].name, "color");
  EXPECT_EQ(info.channels[1].name, "depth");
  EXPECT_EQ(info.channels[2].name, "normal");
}

TEST(LightfieldCliTest, RenderWritesOneViewPerCameraAndFiltersChangeIt) {
  const std::string dir = FreshTempDir("lightfield_render");
  const CommandResult plain =
      RunRayset("lightfield render " + SmallSlab() + " -o " + dir + "/plain --size 64x48");
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const ImageU8 a = ReadImageRgb(dir + "/plain/0000.png");
  EXPECT_EQ(a.width(), 64);
  EXPECT_EQ(a.height(), 48);

  const CommandResult filtered = RunRayset(
      "lightfield render " + SmallSlab() + " -o " + dir +
      "/filtered --size 64x48 --filter ripple-h:k=0.1,lambda=0.05 --filter random --gallery");
  ASSERT_EQ(filtered.exit_code, 0) << filtered.output;
  EXPECT_GT(MeanAbsDifference(a, ReadImageRgb(dir + "/filtered/0000.png")), 1.0);
  EXPECT_TRUE(fs::exists(dir + "/filtered/gallery.png"));

  const CommandResult reshaded =
      RunRayset("lightfield render " + SmallSlab() + " -o " + dir +
                "/reshaded --size 64x48 --reshade 'brightness-contrast:brightness=0.2' "
                "--reshade 'relight:position=0 -2 2,color=4 4 4' --interpolation depth");
  ASSERT_EQ(reshaded.exit_code, 0) << reshaded.output;
  EXPECT_GT(MeanAbsDifference(a, ReadImageRgb(dir + "/reshaded/0000.png")), 1.0);
}

TEST(LightfieldCliTest, RendersTheCamerasOfACamsFile) {
  const std::string dir = FreshTempDir("lightfield_cams");
  CameraSet cams;
  cams.base_dir = dir;
  cams.intrinsics = {32, 24, 30, 30, 16, 12};
  for (double x : {-0.1, 0.1}) {
    CameraFrame frame;
    frame.camera =
        PinholeCamera(cams.intrinsics, LookAt(Vec3(x, -4, 0.8), Vec3(0, 0, 0.8), Vec3::UnitZ()));
    cams.frames.push_back(frame);
  }
  WriteTransforms(dir + "/cams.json", cams);
  const CommandResult result =
      RunRayset("lightfield render " + SmallSlab() + " --cameras " + dir + "/cams.json -o " + dir +
                "/out --focal-depth 4.5 "
                "--aperture 2");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(ReadImageRgb(dir + "/out/0001.png").width(), 32);
}

// Eq. 3-12 from the command line: a warp whose velocity is a constant 4 px to the right shows
// each pixel's neighbour 4 columns right (the rendered view as the image file).
TEST(LightfieldCliTest, ImageWarpsAnImageFileByItsVelocityField) {
  const std::string dir = FreshTempDir("lightfield_image");
  ASSERT_EQ(
      RunRayset("lightfield render " + SmallSlab() + " -o " + dir + "/v --size 40x30").exit_code,
      0);
  const std::string view = dir + "/v/0000.png";
  const CommandResult warp = RunRayset("lightfield image " + view + " -o " + dir +
                                       "/w.png --filter \"warp:grid=2 2,dx=4 4 4 4,dy=0 0 0 0\"");
  ASSERT_EQ(warp.exit_code, 0) << warp.output;
  const ImageU8 a = ReadImageRgb(view), b = ReadImageRgb(dir + "/w.png");
  ASSERT_EQ(b.width(), 40);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x + 4 < 40; ++x)
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(b.at(x, y, k), a.at(x + 4, y, k), 1) << x << "," << y;
  ExpectOneLineError(RunRayset("lightfield image " + view + " -o " + dir +
                               "/x.png --filter \"warp:grid=2 2,dx=1 1 1,dy=0 0 0 0\""),
                     "dx needs 4 numbers");
  ExpectOneLineError(
      RunRayset("lightfield image " + view + " -o " + dir + "/x.png --filter wide-angle"),
      "does not apply to a 2D rayset");
  ExpectOneLineError(RunRayset("lightfield image " + view + " -o " + view), "input");
}

TEST(LightfieldCliTest, BadInputGivesOneLine) {
  const std::string dir = FreshTempDir("lightfield_bad");
  ExpectOneLineError(
      RunRayset("lightfield render " + SmallSlab() + " -o " + dir + "/a --interpolation cubic"),
      "--interpolation: cubic not in {nearest,bilinear-st,quadrilinear,depth}");
  ExpectOneLineError(
      RunRayset("lightfield render " + SmallSlab() + " -o " + dir + "/a --filter swirl"),
      "unknown distortion filter 'swirl'");
  ExpectOneLineError(
      RunRayset("lightfield render " + SmallSlab() + " -o " + dir + "/a --filter ripple-v:phase=1"),
      "no parameter 'phase'");
  ExpectOneLineError(RunRayset("lightfield render " + SmallSlab() + " -o " + dir +
                               "/a --filter ripple-h:lambda=-1"),
                     "lambda");
  ExpectOneLineError(
      RunRayset("lightfield render " + SmallSlab() + " -o " + dir + "/a --reshade sepia"),
      "unknown re-shading filter 'sepia'");
  ExpectOneLineError(
      RunRayset("lightfield render " + SmallSlab() + " -o " + dir + "/a --interpolation cubic"),
      "cubic");

  // A camera looking away from the slab.
  CameraSet cams;
  cams.base_dir = dir;
  cams.intrinsics = {16, 12, 15, 15, 8, 6};
  CameraFrame frame;
  frame.camera =
      PinholeCamera(cams.intrinsics, LookAt(Vec3(0, -4, 0.8), Vec3(0, -8, 0.8), Vec3::UnitZ()));
  cams.frames.push_back(frame);
  WriteTransforms(dir + "/away.json", cams);
  ExpectOneLineError(RunRayset("lightfield render " + SmallSlab() + " --cameras " + dir +
                               "/away.json -o " + dir + "/b"),
                     "sees nothing of the light slab");

  // Corrupt and truncated slab files.
  { std::ofstream(dir + "/junk.slab") << "not a rayset"; }
  ExpectOneLineError(RunRayset("lightfield render " + dir + "/junk.slab -o " + dir + "/c"),
                     "junk.slab");
  fs::copy_file(SmallSlab(), dir + "/cut.slab");
  fs::resize_file(dir + "/cut.slab", fs::file_size(dir + "/cut.slab") / 2);
  ExpectOneLineError(RunRayset("lightfield render " + dir + "/cut.slab -o " + dir + "/d"),
                     "cut.slab");
  ExpectOneLineError(RunRayset("lightfield render " + dir + "/missing.slab -o " + dir + "/e"),
                     "missing.slab");

  // Never overwrite an input.
  ExpectOneLineError(RunRayset("lightfield build " + dir + "/cut.slab -o " + dir + "/cut.slab"),
                     "input");
  ExpectOneLineError(RunRayset("lightfield build -o " + dir + "/x.slab --uv-samples 0"), "samples");
}

// Each of these exited 1 (bad_alloc, "cannot create std::vector larger than max_size()"),
// aborted on an Embree assertion, or wrapped round (--size 4294967297x1 rendered 1 x 1).
TEST(LightfieldCliTest, CountsSizesAndLengthsAreCheckedAgainstStatedLimits) {
  const std::string dir = FreshTempDir("lightfield_limits");
  const std::string slab = " -o " + dir + "/x.slab";
  ExpectOneLineError(RunRayset("lightfield build --uv-samples 100000 --st-samples 100000" + slab),
                     "exceeds the limit of 2^40 samples");
  ExpectOneLineError(RunRayset("lightfield build --uv-samples 64 --st-samples 4096" + slab),
                     "68719476736 rays to trace exceed the limit of 134217728 (2^27) samples");
  ExpectOneLineError(
      RunRayset("lightfield build --uv-samples 2 --st-samples 4 --uv-size 1e308" + slab),
      "within the limit of 1e+06 m");
  const std::string views = " -o " + dir + "/views";
  ExpectOneLineError(RunRayset("lightfield render " + SmallSlab() + " --size 4294967297x1" + views),
                     "--size '4294967297x1': 4294967297 is too large");
  ExpectOneLineError(RunRayset("lightfield render " + SmallSlab() + " --size 30000x30000" + views),
                     "size 30000x30000 exceeds the limit of 268435456 pixels");
  EXPECT_FALSE(fs::exists(dir + "/x.slab"));
  EXPECT_FALSE(fs::exists(dir + "/views"));
}

}  // namespace
}  // namespace rayset::cli

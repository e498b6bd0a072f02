#include "rayset/spiral/spiral_object.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace rayset::spiral {
namespace {

TEST(SpiralTextureStats, CountsFollowEqs411And412) {
  const raysets::ParametricPlane rectangle{Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  const double k = 1.0 / 16;
  const raysets::SpiralTexture texture(rectangle, 1024, 1024, k);
  const SpiralTextureStats stats = TextureStats(texture);
  // Eq. 4-12: m' = MN / (4k²).
  EXPECT_DOUBLE_EQ(stats.two_plane_samples, 1024.0 * 1024 / (4 * k * k));
  // Eq. 4-11's closed form, which the counted pixels exceed (the pole's sample has full weight in
  // their Riemann sum): by 2.5 % at this size and k.
  const double closed_form = raysets::SpiralTextureSampleCountClosedForm(k, 1024, 1024);
  EXPECT_NEAR(double(stats.samples) / closed_form, 1, 0.03);
  // The pole's image has the full resolution; those near the equator are narrower.
  EXPECT_EQ(texture.ImageWidth(0), 1024);
  EXPECT_GE(stats.min_image_width_px, 1);
  EXPECT_LT(stats.min_image_width_px, 1024);
  EXPECT_GE(stats.min_image_height_px, 1);
  EXPECT_LE(stats.min_image_height_px, 1024);
  for (int q = 0; q < texture.directions().count(); ++q) {
    EXPECT_GE(texture.ImageWidth(q), stats.min_image_width_px);
    EXPECT_GE(texture.ImageHeight(q), stats.min_image_height_px);
  }
}

TEST(DescribeSpiralObject, NamesEveryTextureAndTheTwoPlaneRatio) {
  const raysets::ParametricPlane rectangle{Vec3::Zero(), Vec3(0.5, 0, 0), Vec3(0, 0.25, 0)};
  SpiralObject object;
  object.zero_rgb = {10, 20, 30};
  for (int t = 0; t < 2; ++t) {
    SpiralTextureData& texture = object.textures.emplace_back(
        SpiralTextureData{raysets::SpiralTexture(rectangle, 64, 32, 1.0 / 8), {}, {}, {}});
    texture.ldi.width = 64;
    texture.ldi.height = 32;
    texture.ldi.max_depth_m = 0.5;
    texture.ldi.offsets.assign(64 * 32 + 1, 0);
    for (int q = 0; q < texture.geometry.directions().count(); ++q)
      texture.vd.emplace_back(texture.geometry.ImageWidth(q), texture.geometry.ImageHeight(q), 3);
    texture.code = EncodeRaw(texture.vd);
  }
  const std::vector<std::string> lines = DescribeSpiralObject(object);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "zero-difference colour: 10 20 30");
  const raysets::SpiralTexture& g = object.textures[0].geometry;
  EXPECT_NE(lines[1].find("texture 0: normal (0.000, 0.000, 1.000), 0.5 x 0.25 m, 64x32 px"),
            std::string::npos)
      << lines[1];
  EXPECT_NE(lines[2].find(fmt::format("{} directions", g.directions().count())), std::string::npos);
  // Eq. 4-12 over Eq. 4-10's count, for both textures together.
  const double ratio = raysets::TwoPlaneSampleCount(1.0 / 8, 64, 32) / double(g.SampleCount());
  EXPECT_NE(lines[3].find(fmt::format("{} view-dependent samples", 2 * g.SampleCount())),
            std::string::npos)
      << lines[3];
  EXPECT_NE(lines[3].find(fmt::format("ratio {:.3f}", ratio)), std::string::npos) << lines[3];
}

}  // namespace
}  // namespace rayset::spiral

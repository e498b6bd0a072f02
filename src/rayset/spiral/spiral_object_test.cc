#include "rayset/spiral/spiral_object.h"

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

}  // namespace
}  // namespace rayset::spiral

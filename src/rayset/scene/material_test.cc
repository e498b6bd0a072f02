#include "rayset/scene/material.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::scene {
namespace {

TEST(BlinnPhongTest, DiffuseOnlyIsAlbedoOverPi) {
  Material material;
  const Vec3 albedo(0.2, 0.5, 0.8);
  const Vec3 brdf = BlinnPhongBrdf(material, albedo, Vec3::UnitZ(), Vec3(0.6, 0, 0.8),
                                   Vec3(-0.3, 0.1, 1).normalized());
  EXPECT_TRUE(brdf.isApprox(albedo / std::numbers::pi, 1e-12));
}

TEST(BlinnPhongTest, ZeroBelowTheSurface) {
  Material material;
  material.specular = Vec3::Constant(0.5);
  EXPECT_EQ(
      BlinnPhongBrdf(material, Vec3::Ones(), Vec3::UnitZ(), Vec3(0, 0.6, -0.8), Vec3::UnitZ()),
      Vec3::Zero());
}

TEST(BlinnPhongTest, HighlightPeaksAtTheMirrorDirection) {
  Material material;
  material.specular = Vec3::Constant(0.4);
  material.shininess = 100;
  const Vec3 normal = Vec3::UnitZ();
  const double light_angle = 35 * std::numbers::pi / 180;
  const Vec3 to_light(std::sin(light_angle), 0, std::cos(light_angle));
  // Scan viewing directions in the plane of incidence, angle from the normal in (−90°, 90°).
  double best_angle = 0, best_value = -1;
  for (int step = -890; step <= 890; ++step) {
    const double view_angle = step * 0.1 * std::numbers::pi / 180;
    const Vec3 to_viewer(std::sin(view_angle), 0, std::cos(view_angle));
    const double value = BlinnPhongBrdf(material, Vec3::Zero(), normal, to_light, to_viewer).x();
    if (value > best_value) best_value = value, best_angle = view_angle;
  }
  EXPECT_NEAR(best_angle, -light_angle, 0.1 * std::numbers::pi / 180);
  // At the mirror direction h = n, so the lobe is k_s (s + 8) / (8π).
  EXPECT_NEAR(best_value, 0.4 * 108 / (8 * std::numbers::pi), 1e-9);
}

TEST(BlinnPhongTest, HighlightDependsOnTheViewDirection) {
  Material material;
  material.specular = Vec3::Constant(0.5);
  const Vec3 to_light = Vec3(1, 0, 1).normalized();
  const Vec3 mirror = Vec3(-1, 0, 1).normalized();
  const Vec3 albedo = Vec3::Constant(0.3);
  const double at_mirror = BlinnPhongBrdf(material, albedo, Vec3::UnitZ(), to_light, mirror).x();
  const double overhead =
      BlinnPhongBrdf(material, albedo, Vec3::UnitZ(), to_light, Vec3::UnitZ()).x();
  EXPECT_GT(at_mirror, 10 * overhead);
}

TEST(MaterialTest, CheckRejectsBadValues) {
  Material material;
  material.specular = Vec3(0, 2, 0);
  EXPECT_THROW(material.Check(), InputError);
  material.specular = Vec3::Zero();
  material.shininess = -1;
  EXPECT_THROW(material.Check(), InputError);
}

}  // namespace
}  // namespace rayset::scene

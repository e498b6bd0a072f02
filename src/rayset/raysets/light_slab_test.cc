#include "rayset/raysets/light_slab.h"

#include <random>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/raysets/object_image.h"
#include "rayset/raysets/perspective.h"
#include "rayset/raysets/testing.h"

namespace rayset::raysets {
namespace {

const Lattice kLattice(
    {{"u", 4, -1, 0.5}, {"v", 3, -0.5, 0.5}, {"s", 6, -2, 0.8}, {"t", 5, -1, 0.5}});

// The usual slab: two parallel planes, z = 0 (UV) and z = 1 (ST).
LightSlab ParallelSlab() {
  return LightSlab({Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()},
                   {Vec3(0, 0, 1), 0.5 * Vec3::UnitX(), 0.5 * Vec3::UnitY()}, kLattice);
}

// Two planes in general position: sheared, tilted, crossing far from the samples.
LightSlab GeneralSlab() {
  return LightSlab({Vec3(0.2, 0.1, 0), Vec3(1, 0.1, 0.05), Vec3(0, 1, 0.1)},
                   {Vec3(0, 0.3, 2), Vec3(0.7, 0, -0.2), Vec3(0.1, 0.6, 0.1)}, kLattice);
}

TEST(LightSlabTest, RayStartsOnUvAndPassesThroughSt) {
  const LightSlab slab = ParallelSlab();
  slab.ForEachSample([&](std::int64_t, const Params& u, const Ray& ray) {
    EXPECT_LT((ray.origin - Vec3(u[0], u[1], 0)).norm(), 1e-12);
    const Vec3 st(0.5 * u[2], 0.5 * u[3], 1);
    EXPECT_LT(testing::DistanceToLine(ray, st), 1e-12);
    EXPECT_GT(ray.direction.z(), 0);
  });
}

TEST(LightSlabTest, ReverseInvertsSupportUnderFreeSpace) {
  testing::ExpectReverseInvertsSupport(ParallelSlab(), 1e-9);
  testing::ExpectReverseInvertsSupport(GeneralSlab(), 1e-9);
  const LightSlab slab = GeneralSlab();
  std::mt19937 rng(11);
  for (int n = 0; n < 50; ++n) {
    const Params u = testing::RandomParams(slab.lattice(), &rng);
    const Ray ray = slab.Support(u);
    const auto moved = slab.Reverse(Ray(ray.At(-3.0 + 0.2 * n), ray.direction));
    ASSERT_TRUE(moved.has_value());
    EXPECT_NEAR((*moved - u).norm(), 0, 1e-9);
  }
}

TEST(LightSlabTest, RaysTravellingBackOrAlongThePlanesHaveNoParameters) {
  const LightSlab slab = ParallelSlab();
  EXPECT_FALSE(slab.Reverse(Ray(Vec3(0, 0, 0.5), -Vec3::UnitZ())).has_value());
  EXPECT_FALSE(slab.Reverse(Ray(Vec3(0, 0, 0.5), Vec3::UnitX())).has_value());
}

TEST(LightSlabTest, WithFixedUvItIsAPerspectiveImage) {
  for (const LightSlab& slab : {ParallelSlab(), GeneralSlab()}) {
    const double u = 0.3, v = -0.4;
    // Eq. 3-4 with C = F(u, v), d = G(0, 0) − C, p and q the ST plane's axes.
    const Vec3 center = slab.uv_plane().At(u, v);
    const PerspectiveImage image(center, slab.st_plane().origin - center, slab.st_plane().a_axis,
                                 slab.st_plane().b_axis,
                                 Lattice({kLattice.axis(2), kLattice.axis(3)}));
    std::mt19937 rng(1);
    for (int n = 0; n < 100; ++n) {
      const Params st = testing::RandomParams(image.lattice(), &rng);
      Params uvst(4);
      uvst << u, v, st[0], st[1];
      testing::ExpectSameRay(image.Support(st), slab.Support(uvst), 1e-12);
    }
  }
}

TEST(LightSlabTest, WithFixedStItIsAnObjectImage) {
  for (const LightSlab& slab : {ParallelSlab(), GeneralSlab()}) {
    const double s = -1.1, t = 0.6;
    const ObjectImage image(slab.uv_plane(), slab.st_plane().At(s, t),
                            Lattice({kLattice.axis(0), kLattice.axis(1)}));
    std::mt19937 rng(2);
    for (int n = 0; n < 100; ++n) {
      const Params uv = testing::RandomParams(image.lattice(), &rng);
      Params uvst(4);
      uvst << uv[0], uv[1], s, t;
      testing::ExpectSameRay(image.Support(uv), slab.Support(uvst), 1e-12);
    }
  }
}

TEST(LightSlabTest, RejectsTheSamePlaneTwiceAndWrongLattices) {
  const ParametricPlane plane{Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};
  const ParametricPlane same{Vec3(3, 1, 0), Vec3::UnitY(), Vec3::UnitX()};
  EXPECT_THROW(LightSlab(plane, same, kLattice), InputError);
  EXPECT_THROW(LightSlab(plane, {Vec3(0, 0, 1), Vec3::UnitX(), Vec3::UnitY()},
                         Lattice({{"u", 2, 0, 1}, {"v", 2, 0, 1}})),
               InputError);
}

}  // namespace
}  // namespace rayset::raysets

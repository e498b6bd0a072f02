#include "rayset/edit/local_reshading.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/edit/test_rayset.h"

namespace rayset::edit {
namespace {

using testing::ParallelTestRayset;

constexpr float kInf = std::numeric_limits<float>::infinity();

// A 5x4 parallel image of grey 0.5, depth 2 + u (distance along +z), normals facing −z, and
// object id 3; sample (0, 0) sees nothing.
struct Fixture {
  ParallelTestRayset rayset{Lattice({{"u", 5, 0, 1}, {"v", 4, 0, 1}})};
  AttributeStore store{20};
  Fixture(bool with_normals = true) {
    store.Add(channel::kColor, 3, 0.5f);
    AttributeChannel& depth = store.Add(channel::kDepth, 1);
    for (int i = 0; i < 20; ++i) depth.at(i)[0] = 2.f + float(i % 5);
    depth.at(0)[0] = kInf;
    if (with_normals) {
      AttributeChannel& normal = store.Add(channel::kNormal, 3);
      for (int i = 0; i < 20; ++i) normal.at(i)[2] = -1;
    }
    store.Add(channel::kObjectId, 1, 3);
  }
  const float* Color(int i) const { return store.Get(channel::kColor).at(i); }
};

ParamRegion Box(double u0, double u1, double v0, double v1) {
  ParamRegion region;
  region.lo = Params(2);
  region.hi = Params(2);
  region.lo << u0, v0;
  region.hi << u1, v1;
  return region;
}

TEST(PaintFilterTest, BlendsInsideTheRegionOnly) {
  Fixture f;
  PaintFilter(Box(1, 2, 0, 10), Vec3(1, 0, 0.25), 0.5).Apply(f.rayset, f.store);
  for (int i = 0; i < 20; ++i) {
    const int u = i % 5;
    const bool inside = u >= 1 && u <= 2;
    EXPECT_FLOAT_EQ(f.Color(i)[0], inside ? 0.75f : 0.5f) << i;
    EXPECT_FLOAT_EQ(f.Color(i)[1], inside ? 0.25f : 0.5f) << i;
    EXPECT_FLOAT_EQ(f.Color(i)[2], inside ? 0.375f : 0.5f) << i;
  }
  EXPECT_THROW(PaintFilter(Box(0, 1, 0, 1), Vec3::Ones(), 1.5), InputError);
}

TEST(CutOutFilterTest, RemovesTheSurfaceInsideTheRegion) {
  Fixture f;
  CutOutFilter(Box(3, 4, 2, 3), Vec3(0, 0, 1)).Apply(f.rayset, f.store);
  for (int i = 0; i < 20; ++i) {
    const bool inside = i % 5 >= 3 && i / 5 >= 2;
    EXPECT_EQ(f.Color(i)[2], inside ? 1.f : 0.5f) << i;
    EXPECT_EQ(std::isinf(f.store.Get(channel::kDepth).at(i)[0]), inside || i == 0) << i;
    EXPECT_EQ(f.store.Get(channel::kObjectId).at(i)[0], inside ? -1.f : 3.f) << i;
    EXPECT_EQ(f.store.Get(channel::kNormal).at(i)[2], inside ? 0.f : -1.f) << i;
  }
}

TEST(RegionTest, ChecksItsDimension) {
  Fixture f;
  ParamRegion wrong = ParamRegion::Everything(3);
  EXPECT_THROW(PaintFilter(wrong, Vec3::Ones(), 1).Apply(f.rayset, f.store), InputError);
  EXPECT_TRUE(ParamRegion::Everything(2).Contains(Params::Constant(2, 1e300)));
}

// The surface point of sample (u, v) is (u, v, depth); the light sits at L.
TEST(RelightFilterTest, UsesNormalsAndDistanceWhenStored) {
  Fixture f;
  RelightOptions options;
  options.position = Vec3(1, 2, -1);
  options.light_rgb = Vec3(4, 2, 0);
  options.ambient = 0.25;
  RelightFilter(options).Apply(f.rayset, f.store);
  for (int i = 1; i < 20; ++i) {
    const Vec3 p(i % 5, i / 5, 2 + i % 5);
    const Vec3 to_light = options.position - p;
    const double cosine = std::max(0.0, Vec3(0, 0, -1).dot(to_light.normalized()));
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(f.Color(i)[k],
                  0.5 * (0.25 + options.light_rgb[k] * cosine / to_light.squaredNorm()), 1e-6)
          << i;
  }
  EXPECT_EQ(f.Color(0)[0], 0.5f);  // no surface
}

TEST(RelightFilterTest, FallsBackToDistanceWithoutNormals) {
  Fixture f(/*with_normals=*/false);
  RelightOptions options;
  options.position = Vec3(0, 0, 0);
  options.ambient = 0;
  RelightFilter(options).Apply(f.rayset, f.store);
  for (int i = 1; i < 20; ++i) {
    const Vec3 p(i % 5, i / 5, 2 + i % 5);
    EXPECT_NEAR(f.Color(i)[1], 0.5 / p.squaredNorm(), 1e-6) << i;
  }
}

// Normals stored facing away from the ray's origin are turned around.
TEST(RelightFilterTest, TurnsBackFacingNormals) {
  Fixture f, flipped;
  for (int i = 0; i < 20; ++i) flipped.store.Get(channel::kNormal).at(i)[2] = 1;
  RelightOptions options;
  options.position = Vec3(2, 1, 0);
  RelightFilter(options).Apply(f.rayset, f.store);
  RelightFilter(options).Apply(flipped.rayset, flipped.store);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(f.Color(i)[0], flipped.Color(i)[0]);
}

TEST(RelightFilterTest, NeedsDepth) {
  Fixture f;
  AttributeStore colour_only(20);
  colour_only.Add(channel::kColor, 3);
  EXPECT_THROW(RelightFilter(RelightOptions()).Apply(f.rayset, colour_only), InputError);
  RelightOptions bad;
  bad.ambient = -1;
  EXPECT_THROW(RelightFilter{bad}, InputError);
}

}  // namespace
}  // namespace rayset::edit

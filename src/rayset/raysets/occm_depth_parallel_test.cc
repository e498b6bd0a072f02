#include "rayset/raysets/occm_depth_parallel.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "rayset/core/attributes.h"
#include "rayset/core/error.h"
#include "rayset/raysets/testing.h"

namespace rayset::raysets {
namespace {

// An analytic object for the creation paths: a sphere of radius 0.6 R off the axis, with a
// colour that depends on the hit point and on the ray's direction (a view-dependent term).
struct SphereHit {
  double distance = INFINITY;
  Vec3 color = Vec3::Zero();
};

SphereHit TraceSphere(const Ray& ray, const Vec3& center, double radius) {
  const Vec3 w = ray.origin - center;
  const double b = w.dot(ray.direction), c = w.squaredNorm() - radius * radius;
  const double disc = b * b - c;
  if (disc < 0) return {};
  const double t = -b - std::sqrt(disc);
  if (t <= 0) return {};
  const Vec3 normal = (ray.At(t) - center) / radius;
  const double highlight = std::pow(std::max(0.0, -normal.dot(ray.direction)), 8);
  return {t, (0.5 * (normal + Vec3::Ones()) * 0.7 + Vec3::Constant(0.3 * highlight))};
}

TEST(OccmCreationTest, DepthParallelImagesGiveTheMosaicsOfDirectSampling) {
  const OccmCylinder cylinder = testing::TiltedOccmCylinder();
  const OccmRayset rayset(cylinder, {16, 30, 20});
  const Vec3 center = cylinder.world_from_cylinder * Vec3(0.1, -0.05, 0.1);
  const double radius = 0.6;
  const OccmSize& size = rayset.size();

  // Direct: trace every ray of the support function.
  AttributeStore samples(rayset.lattice().size());
  samples.Add(channel::kColor, 3);
  samples.Add(channel::kDepth, 1);
  rayset.ForEachSample([&](std::int64_t index, const Params&, const Ray& ray) {
    const SphereHit hit = TraceSphere(ray, center, radius);
    for (int c = 0; c < 3; ++c) samples.Get(channel::kColor).at(index)[c] = float(hit.color[c]);
    samples.Get(channel::kDepth).at(index)[0] = float(hit.distance);
  });
  Occm direct(rayset, 16);
  direct.StoreSamples(rayset, samples);

  // 4.1.2: a turntable of depth parallel images, image plane 1.5 R before the axis.
  std::vector<DepthParallelImage> images(size.angles);
  for (int j = 0; j < size.angles; ++j) {
    images[j].color = ImageF(size.mosaics, size.rows, 3);
    images[j].depth = ImageF(size.mosaics, size.rows, 1);
    images[j].plane_distance_m = 1.5 * cylinder.radius_m;
    for (int k = 0; k < size.rows; ++k) {
      for (int c = 0; c < size.mosaics; ++c) {
        const SphereHit hit = TraceSphere(
            DepthParallelRay(rayset, j, c, k, images[j].plane_distance_m), center, radius);
        for (int ch = 0; ch < 3; ++ch) images[j].color.at(c, k, ch) = float(hit.color[ch]);
        images[j].depth.at(c, k) = float(hit.distance);
      }
    }
  }
  const Occm converted = OccmFromDepthParallelImages(rayset, images, 16);

  // The same mosaics, up to float rounding of the traced values (a code may move by one).
  int hits = 0, differing = 0;
  for (int j = 0; j < size.angles; ++j) {
    for (int i = 0; i < size.mosaics; ++i) {
      for (int k = 0; k < size.rows; ++k) {
        const int a = direct.depth_code(i, j, k), b = converted.depth_code(i, j, k);
        ASSERT_EQ(a == 0, b == 0) << "hit/miss differ at " << i << " " << j << " " << k;
        ASSERT_LE(std::abs(a - b), 1);
        hits += a != 0;
        for (int ch = 0; ch < 3; ++ch) {
          const int ca = direct.color_column(i, j)[3 * k + ch];
          const int cb = converted.color_column(i, j)[3 * k + ch];
          ASSERT_LE(std::abs(ca - cb), 1);
          differing += ca != cb;
        }
      }
    }
  }
  EXPECT_GT(hits, size.samples() / 5);
  EXPECT_LT(differing, size.samples() / 1000 + 1);

  // Depth decodes to the distance from the cylinder to the sphere along each ray.
  for (int n = 0; n < 50; ++n) {
    const int i = n % size.mosaics, j = (7 * n) % size.angles, k = (3 * n) % size.rows;
    Params u(3);
    u << rayset.Radius(i), rayset.Angle(j), rayset.Height(k);
    const SphereHit hit = TraceSphere(rayset.Support(u), center, radius);
    const double chord = rayset.ChordLength(u[0]);
    const double decoded = DequantizeDepth(converted.depth_code(i, j, k), chord, 16);
    if (std::isinf(hit.distance)) {
      EXPECT_TRUE(std::isinf(decoded));
    } else {
      EXPECT_NEAR(decoded, hit.distance, chord / 65534);
    }
  }

  images[3].depth = ImageF(size.mosaics, size.rows + 1, 1);
  EXPECT_THROW(OccmFromDepthParallelImages(rayset, images, 8), InputError);
}

}  // namespace
}  // namespace rayset::raysets

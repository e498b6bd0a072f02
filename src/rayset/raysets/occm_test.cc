#include "rayset/raysets/occm.h"

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/raysets/testing.h"

namespace rayset::raysets {
namespace {

constexpr double kPi = std::numbers::pi;

OccmCylinder TiltedCylinder() {
  OccmCylinder cylinder;
  cylinder.world_from_cylinder.linear() =
      Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  cylinder.world_from_cylinder.translation() = Vec3(0.3, -1.2, 2.0);
  cylinder.radius_m = 0.8;
  cylinder.height_m = 1.5;
  return cylinder;
}

TEST(OccmRaysetTest, SupportStartsOnTheCylinderTangentToTheCircleOfRadiusR) {
  const OccmCylinder cylinder = TiltedCylinder();
  const OccmRayset rayset(cylinder, {12, 40, 10});
  const Isometry3 cylinder_from_world = cylinder.world_from_cylinder.inverse();
  std::mt19937 rng(3);
  for (int n = 0; n < 300; ++n) {
    const Params u = testing::RandomParams(rayset.lattice(), &rng);
    const double r = u[0], alpha = u[1], v = u[2];
    const Ray ray = rayset.Support(u);
    const Vec3 start = cylinder_from_world * ray.origin;
    const Vec3 direction = cylinder_from_world.linear() * ray.direction;
    // On the cylinder, at height v, horizontal with θ = α − π/2 (Eq. 4-1).
    EXPECT_NEAR(std::hypot(start.x(), start.y()), cylinder.radius_m, 1e-12);
    EXPECT_NEAR(start.z(), v, 1e-12);
    EXPECT_NEAR(direction.z(), 0, 1e-12);
    EXPECT_NEAR(std::remainder(Theta(direction) - (alpha - kPi / 2), 2 * kPi), 0, 1e-12);
    // The line touches the circle of radius |r| at r (cos α, sin α) (Fig. 4-1), and enters the
    // cylinder where it starts: the tangent point lies ahead, half a chord away.
    const Vec3 tangent(r * std::cos(alpha), r * std::sin(alpha), v);
    const Ray local(start, direction);
    EXPECT_NEAR(testing::DistanceToLine(local, tangent), 0, 1e-12);
    EXPECT_NEAR((tangent - start).dot(direction), rayset.ChordLength(r) / 2, 1e-12);
  }
}

TEST(OccmRaysetTest, ReverseInvertsSupport) {
  const OccmRayset rayset(TiltedCylinder(), {8, 24, 6});
  testing::ExpectReverseInvertsSupport(rayset, 1e-9, 500);
}

TEST(OccmRaysetTest, ReverseGivesTheSameParametersAnywhereAlongTheLine) {
  const OccmRayset rayset(TiltedCylinder(), {8, 24, 6});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> shift(-3, 3);
  for (int n = 0; n < 200; ++n) {
    const Params u = testing::RandomParams(rayset.lattice(), &rng);
    const Ray ray = rayset.Support(u);
    const std::optional<Params> back = rayset.Reverse(Ray(ray.At(shift(rng)), ray.direction));
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR((*back)[0], u[0], 1e-9);
    EXPECT_NEAR(std::remainder((*back)[1] - u[1], 2 * kPi), 0, 1e-9);
    EXPECT_NEAR((*back)[2], u[2], 1e-9);
    // The opposite direction along the same line is a different ray: α differs by π, r flips.
    const std::optional<Params> reversed = rayset.Reverse(Ray(ray.origin, -ray.direction));
    ASSERT_TRUE(reversed.has_value());
    EXPECT_NEAR((*reversed)[0], -u[0], 1e-9);
    EXPECT_NEAR(std::remainder((*reversed)[1] - u[1] - kPi, 2 * kPi), 0, 1e-9);
  }
}

TEST(OccmRaysetTest, ReverseRejectsRaysOutsideTheRayset) {
  const OccmCylinder cylinder = TiltedCylinder();
  const OccmRayset rayset(cylinder, {8, 24, 6});
  const Isometry3& world = cylinder.world_from_cylinder;
  const Vec3 x = world.linear() * Vec3::UnitX(), y = world.linear() * Vec3::UnitY(),
             z = world.linear() * Vec3::UnitZ();
  const Vec3 o = world.translation();
  // Not horizontal; passing beyond the rim; above the top.
  EXPECT_FALSE(rayset.Reverse(Ray(o - 2 * x, x + 0.1 * z)).has_value());
  EXPECT_FALSE(rayset.Reverse(Ray(o - 2 * x + 0.81 * y, x)).has_value());
  EXPECT_FALSE(rayset.Reverse(Ray(o - 2 * x + 0.76 * z, x)).has_value());
  EXPECT_TRUE(rayset.Reverse(Ray(o - 2 * x + 0.79 * y + 0.74 * z, x)).has_value());
}

TEST(OccmRaysetTest, JsonRoundTripAndSlabs) {
  const OccmRayset rayset(TiltedCylinder(), {8, 24, 6});
  const OccmRayset copy = OccmRayset::FromJson(rayset.ToJson());
  EXPECT_EQ(copy.ToJson(), rayset.ToJson());
  const OccmRayset slab = rayset.AngleSlab(5, 3);
  EXPECT_EQ(slab.lattice().size(), 8 * 3 * 6);
  EXPECT_DOUBLE_EQ(slab.lattice().axis(1).Value(0), rayset.Angle(5));
  EXPECT_EQ(OccmRayset::FromJson(slab.ToJson()).ToJson(), slab.ToJson());
  EXPECT_THROW(rayset.AngleSlab(22, 3), InputError);
  nlohmann::json bad = rayset.ToJson();
  bad.erase("radius_m");
  EXPECT_THROW(OccmRayset::FromJson(bad), InputError);
}

TEST(OccmSizeTest, KeepsTheDiameterToHeightRatio) {
  OccmCylinder tall;
  tall.radius_m = 0.25;
  tall.height_m = 1.0;
  const OccmSize size = DeriveOccmSize(tall, {});
  EXPECT_EQ(size.rows, 336);
  EXPECT_EQ(size.mosaics, 168);
  // 2πR / M = 2R / N within one angle.
  EXPECT_NEAR(size.angles, kPi * size.mosaics, 1.0);
  EXPECT_EQ(size.angles % 2, 0);

  OccmSamplingOptions options;
  options.mosaics = 50;
  const OccmSize from_mosaics = DeriveOccmSize(tall, options);
  EXPECT_EQ(from_mosaics.rows, 100);
  // The thesis's Happy Buddha configuration, given in full.
  options = {175, 336, 540};
  const OccmSize buddha = DeriveOccmSize(tall, options);
  EXPECT_EQ(buddha.mosaics, 175);
  EXPECT_EQ(buddha.rows, 336);
  EXPECT_EQ(buddha.angles, 540);
  options = {};
  options.rows = -1;
  EXPECT_THROW(DeriveOccmSize(tall, options), InputError);
}

TEST(OccmDepthTest, QuantisationFollowsEquation4_2) {
  const double chord = 2.0;
  EXPECT_EQ(QuantizeDepth(INFINITY, chord, 8), 0);
  EXPECT_EQ(QuantizeDepth(0, chord, 8), 255);
  EXPECT_EQ(QuantizeDepth(chord, chord, 8), 1);
  EXPECT_EQ(QuantizeDepth(chord / 2, chord, 8), 128);
  EXPECT_EQ(QuantizeDepth(0, chord, 16), 65535);
  EXPECT_EQ(QuantizeDepth(chord, chord, 16), 1);
  EXPECT_TRUE(std::isinf(DequantizeDepth(0, chord, 8)));
  for (double depth = 0; depth <= chord; depth += 0.01) {
    EXPECT_NEAR(DequantizeDepth(QuantizeDepth(depth, chord, 8), chord, 8), depth,
                chord / 254 / 2 + 1e-12);
    EXPECT_NEAR(DequantizeDepth(QuantizeDepth(depth, chord, 16), chord, 16), depth,
                chord / 65534 / 2 + 1e-12);
  }
}

TEST(BoundingCylinderTest, IsTheSmallestEnclosingCylinderAboutTheAxis) {
  // Points inside a circle of radius 2 about (1, −1), three of them on it, between z = −1 and 3,
  // with the axis along world y (so the cylinder's z is the world's y).
  std::vector<Vec3> points;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int n = 0; n < 500; ++n) {
    const double rho = 2 * std::sqrt(unit(rng)) * 0.99, angle = 2 * kPi * unit(rng);
    points.emplace_back(1 + rho * std::cos(angle), -1 + 4 * unit(rng), -1 + rho * std::sin(angle));
  }
  for (double angle : {0.3, 2.5, 4.4}) {
    points.emplace_back(1 + 2 * std::cos(angle), 0, -1 + 2 * std::sin(angle));
  }
  points.emplace_back(1, -1, -1);
  points.emplace_back(1, 3, -1);
  const OccmCylinder cylinder = BoundingCylinder(points, Vec3::UnitY(), 0);
  EXPECT_NEAR(cylinder.radius_m, 2, 1e-9);
  EXPECT_NEAR(cylinder.height_m, 4, 1e-9);
  EXPECT_NEAR((cylinder.world_from_cylinder.translation() - Vec3(1, 1, -1)).norm(), 0, 1e-9);
  EXPECT_NEAR((cylinder.world_from_cylinder.linear().col(2) - Vec3::UnitY()).norm(), 0, 1e-12);

  EXPECT_THROW(BoundingCylinder({}, Vec3::UnitZ()), InputError);
  EXPECT_THROW(BoundingCylinder({Vec3(0, 0, 0), Vec3(1, 1, 0)}, Vec3::UnitZ()), InputError);
}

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
  const OccmCylinder cylinder = TiltedCylinder();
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

TEST(OccmCoverageTest, FollowsTheDepthCode) {
  Occm occm(OccmRayset(TiltedCylinder(), {3, 4, 5}), 8);
  EXPECT_EQ(occm.coverage(1, 2, 3), 0);
  occm.set_depth_code(1, 2, 3, 40);
  EXPECT_EQ(occm.coverage(1, 2, 3), 255);
  occm.set_coverage(1, 2, 3, 17);
  EXPECT_EQ(occm.coverage_column(1, 2)[3], 17);
  EXPECT_THROW(occm.set_coverage(1, 2, 3, 0), InputError);
  EXPECT_THROW(occm.set_coverage(1, 2, 4, 9), InputError);
  occm.set_depth_code(1, 2, 3, 0);
  EXPECT_EQ(occm.coverage(1, 2, 3), 0);
}

}  // namespace
}  // namespace rayset::raysets

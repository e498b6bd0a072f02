#include "rayset/raysets/testing.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace rayset::raysets::testing {
namespace {

void ExpectSameParams(const Lattice& lattice, const Params& expected,
                      const std::optional<Params>& actual, double tolerance) {
  ASSERT_TRUE(actual.has_value()) << "no parameters for the ray of " << expected.transpose();
  ASSERT_EQ(actual->size(), expected.size());
  for (int i = 0; i < expected.size(); ++i) {
    double difference = (*actual)[i] - expected[i];
    if (lattice.axis(i).periodic) difference = std::remainder(difference, 2 * std::numbers::pi);
    EXPECT_NEAR(difference, 0, tolerance)
        << "axis " << lattice.axis(i).name << " of " << expected.transpose() << " came back as "
        << actual->transpose();
  }
}

}  // namespace

Params RandomParams(const Lattice& lattice, std::mt19937* rng) {
  Params u(lattice.dimension());
  for (int i = 0; i < lattice.dimension(); ++i) {
    const LatticeAxis& axis = lattice.axis(i);
    std::uniform_real_distribution<double> index(-0.5, axis.count - 0.5);
    u[i] = axis.first + index(*rng) * axis.step;
  }
  return u;
}

void ExpectReverseInvertsSupport(const Rayset& rayset, double tolerance, int random_count) {
  const Lattice& lattice = rayset.lattice();
  for (std::int64_t index = 0; index < lattice.size(); ++index) {
    const Params u = lattice.ParamsAt(index);
    ExpectSameParams(lattice, u, rayset.Reverse(rayset.Support(u)), tolerance);
  }
  std::mt19937 rng(7);
  for (int n = 0; n < random_count; ++n) {
    const Params u = RandomParams(lattice, &rng);
    ExpectSameParams(lattice, u, rayset.Reverse(rayset.Support(u)), tolerance);
  }
}

void ExpectSameRay(const Ray& expected, const Ray& actual, double tolerance) {
  EXPECT_LE((expected.origin - actual.origin).norm(), tolerance)
      << "origin " << expected.origin.transpose() << " vs " << actual.origin.transpose();
  EXPECT_LE((expected.direction - actual.direction).norm(), tolerance)
      << "direction " << expected.direction.transpose() << " vs " << actual.direction.transpose();
}

double DistanceToLine(const Ray& ray, const Vec3& point) {
  const Vec3 w = point - ray.origin;
  return (w - w.dot(ray.direction) * ray.direction).norm();
}

OccmCylinder TiltedOccmCylinder() {
  OccmCylinder cylinder;
  cylinder.world_from_cylinder.linear() =
      Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  cylinder.world_from_cylinder.translation() = Vec3(0.3, -1.2, 2.0);
  cylinder.radius_m = 0.8;
  cylinder.height_m = 1.5;
  return cylinder;
}

}  // namespace rayset::raysets::testing

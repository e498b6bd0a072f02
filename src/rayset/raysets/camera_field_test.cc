#include "rayset/raysets/camera_field.h"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/raysets/camera_field_fit.h"
#include "rayset/raysets/testing.h"

namespace rayset::raysets {
namespace {

constexpr double kPi = std::numbers::pi;

Intrinsics TestIntrinsics() {
  Intrinsics k;
  k.width = 64;
  k.height = 48;
  k.fx = k.fy = 50;
  k.cx = 32;
  k.cy = 24;
  return k;
}

std::vector<PinholeCamera> Grid(int cols, int rows, double spacing, double jitter, int seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-jitter, jitter);
  std::vector<PinholeCamera> cameras;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      Isometry3 pose = Isometry3::Identity();
      pose.translation() = Vec3(c * spacing + noise(rng), r * spacing + noise(rng), noise(rng));
      cameras.emplace_back(TestIntrinsics(), pose);
    }
  return cameras;
}

// Cameras on a cylinder about the y axis (image y along +y).
std::vector<PinholeCamera> Ring(int cols, int rows, double radius, double arc, bool inward) {
  std::vector<PinholeCamera> cameras;
  const bool full = std::abs(arc - 2 * kPi) < 1e-12;
  const double step = full ? arc / cols : arc / (cols - 1);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double a = c * step;
      const Vec3 centre(radius * std::sin(a), 0.4 * r, -radius * std::cos(a));
      const Vec3 out = Vec3(centre.x(), 0, centre.z()).normalized();
      cameras.emplace_back(TestIntrinsics(),
                           LookAt(centre, centre + (inward ? -out : out), -Vec3::UnitY()));
    }
  return cameras;
}

std::vector<std::optional<std::array<int, 2>>> NoGrid(std::size_t n) {
  return std::vector<std::optional<std::array<int, 2>>>(n);
}

TEST(CameraField, PlanarSupportIsEquation6_2AndReverseInvertsIt) {
  const FieldLayout layout = FitCameraField(Grid(3, 2, 0.5, 0, 1), std::nullopt, NoGrid(6));
  const CameraFieldRayset field(layout.surface, 3, 2, TestIntrinsics());
  Params u(4);
  u << 1.3, 0.4, 10.5, 40.25;
  const Ray ray = field.Support(u);
  // Eq. 6-2: origin F(u, v); direction f·n + F(s, t) − F(0, 0) with the plane's unit axes.
  EXPECT_NEAR((ray.origin - Vec3(0.65, 0.2, 0)).norm(), 0, 1e-9);
  const Vec3 expected = Vec3((10.5 - 32) / 50, (40.25 - 24) / 50, 1).normalized();
  EXPECT_NEAR((ray.direction - expected).norm(), 0, 1e-9);
  const std::optional<Params> back = field.Reverse(ray);
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(((*back) - u).norm(), 0, 1e-9);
  testing::ExpectReverseInvertsSupport(field, 1e-8);
  // A ray travelling against the normal has no parameters.
  EXPECT_FALSE(field.Reverse(Ray(ray.origin, -ray.direction)).has_value());
}

TEST(CameraField, CylindricalSupportIsEquation6_3) {
  for (const bool inward : {true, false}) {
    const std::vector<PinholeCamera> cameras = Ring(8, 2, 3.0, kPi / 2, inward);
    const FieldLayout layout = FitCameraField(cameras, std::nullopt, NoGrid(cameras.size()));
    const auto& cylinder = dynamic_cast<const CylindricalSurface&>(*layout.surface);
    EXPECT_EQ(cylinder.params().inward, inward);
    EXPECT_NEAR(cylinder.params().radius, 3.0, 1e-9);
    const CameraFieldRayset field(layout.surface, 8, 2, TestIntrinsics());
    Params u(4);
    u << 2.6, 0.5, 50.0, 10.0;
    const Ray ray = field.Support(u);
    // Eq. 6-3 in the frame of the axis: S_θ = θ(u) + arctan(s/f) + kπ, S_φ = arctan(t/√(f²+s²)),
    // with s, t the offsets from the principal point (signs follow the image axes).
    const Vec3 radial = (ray.origin - Vec3(0, ray.origin.y(), 0)).normalized();
    EXPECT_NEAR((ray.origin - Vec3(0, ray.origin.y(), 0)).norm(), 3.0, 1e-9);
    const Vec3 facing = inward ? -radial : radial;
    const Vec3 horizontal = Vec3(ray.direction.x(), 0, ray.direction.z()).normalized();
    const double s = 50.0 - 32, t = 10.0 - 24, f = 50;
    EXPECT_NEAR(std::acos(std::clamp(horizontal.dot(facing), -1.0, 1.0)), std::atan(s / f), 1e-9);
    EXPECT_NEAR(std::asin(std::abs(ray.direction.y())), std::atan(std::abs(t) / std::hypot(f, s)),
                1e-9);
    const std::optional<Params> back = field.Reverse(ray);
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR(((*back) - u).norm(), 0, 1e-9);
  }
}

TEST(CameraField, JsonRoundTrip) {
  const std::vector<PinholeCamera> cameras = Ring(6, 1, 2.0, kPi / 3, true);
  const FieldLayout layout = FitCameraField(cameras, std::nullopt, NoGrid(cameras.size()));
  const CameraFieldRayset field(layout.surface, 6, 1, TestIntrinsics());
  const CameraFieldRayset copy = CameraFieldRayset::FromJson(field.ToJson());
  Params u(4);
  u << 3.2, 0.1, 20, 30;
  EXPECT_NEAR((copy.Support(u).direction - field.Support(u).direction).norm(), 0, 1e-12);
  EXPECT_NEAR((copy.Support(u).origin - field.Support(u).origin).norm(), 0, 1e-12);
}

TEST(CameraFieldFit, InfersPlanarGridWithinTolerance) {
  std::vector<PinholeCamera> cameras = Grid(4, 3, 0.5, 0.02, 7);
  // Shuffled input order: the grid comes from the centres, not from the order.
  std::swap(cameras[0], cameras[7]);
  const FieldLayout layout = FitCameraField(cameras, std::nullopt, NoGrid(12));
  EXPECT_EQ(layout.surface->kind(), "plane");
  EXPECT_EQ(layout.columns, 4);
  EXPECT_EQ(layout.rows, 3);
  EXPECT_EQ(layout.grid[0], (std::array<int, 2>{3, 1}));
  EXPECT_EQ(layout.grid[7], (std::array<int, 2>{0, 0}));
  EXPECT_LE(layout.max_position_deviation, 0.1);
  EXPECT_NEAR(layout.surface->ColumnBaseline(), 0.5, 0.02);
  ASSERT_EQ(layout.report.size(), 3u);
  EXPECT_NE(layout.report[0].find("inferred"), std::string::npos);
}

TEST(CameraFieldFit, RejectsCamerasOffTheGrid) {
  // Jitter of 0.15 steps exceeds the default tolerance of 0.1.
  std::vector<PinholeCamera> cameras = Grid(3, 3, 1.0, 0, 1);
  Isometry3 pose = cameras[4].world_from_cam();
  pose.translation() += Vec3(0.15, 0, 0.1);
  cameras[4] = PinholeCamera(TestIntrinsics(), pose);
  EXPECT_THROW(FitCameraField(cameras, std::nullopt, NoGrid(9)), InputError);
  // A looser tolerance accepts the same rig.
  FieldFitOptions loose;
  loose.position_tolerance = 0.3;
  EXPECT_NO_THROW(FitCameraField(cameras, std::nullopt, NoGrid(9), loose));
  // A missing camera leaves a cell empty.
  cameras.erase(cameras.begin() + 2);
  try {
    FitCameraField(cameras, std::nullopt, NoGrid(8), loose);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no grid"), std::string::npos) << e.what();
  }
}

TEST(CameraFieldFit, UsesGivenGridAndSpec) {
  const std::vector<PinholeCamera> cameras = Ring(5, 2, 2.5, kPi / 4, false);
  FieldSurfaceSpec spec;
  spec.kind = FieldSurfaceSpec::Kind::kCylinder;
  spec.axis_point = Vec3(0, 3, 0);
  spec.axis_direction = Vec3(0, 1, 0);
  spec.radius = 2.5;
  spec.facing_inward = false;
  std::vector<std::optional<std::array<int, 2>>> grid;
  for (int i = 0; i < 10; ++i) grid.push_back(std::array<int, 2>{i % 5, i / 5});
  const FieldLayout layout = FitCameraField(cameras, spec, grid);
  EXPECT_EQ(layout.surface->kind(), "cylinder");
  EXPECT_EQ(layout.columns, 5);
  EXPECT_EQ(layout.rows, 2);
  EXPECT_LE(layout.max_position_deviation, 1e-9);
  for (std::size_t i = 0; i < cameras.size(); ++i)
    EXPECT_NEAR(
        (layout.surface->Point(grid[i]->at(0), grid[i]->at(1)) - cameras[i].center()).norm(), 0,
        1e-9);
  // A wrong radius puts every camera off the surface.
  spec.radius = 2.0;
  EXPECT_THROW(FitCameraField(cameras, spec, grid), InputError);
  // Some frames with a cell and some without.
  grid[3].reset();
  EXPECT_THROW(FitCameraField(cameras, std::nullopt, grid), InputError);
}

TEST(CameraFieldFit, FullRingWrapsAround) {
  const std::vector<PinholeCamera> cameras = Ring(24, 1, 4.0, 2 * kPi, true);
  const FieldLayout layout = FitCameraField(cameras, std::nullopt, NoGrid(24));
  EXPECT_EQ(layout.columns, 24);
  EXPECT_TRUE(layout.surface->periodic_columns());
  // A ray crossing between the last and the first column lands in the wrap-around cell.
  const Vec3 a = layout.surface->Point(23, 0), b = layout.surface->Point(24, 0);
  const Vec3 mid = 0.5 * (a + b);
  const std::optional<SurfaceCrossing> crossing =
      layout.surface->Intersect(mid * 2, -mid.normalized());
  ASSERT_TRUE(crossing.has_value());
  const double u = crossing->u - 24 * std::floor(crossing->u / 24);
  EXPECT_NEAR(u, 23.5, 1e-6);
}

TEST(CameraFieldFit, RejectsCamerasThatFormNoField) {
  // Viewing directions neither parallel nor perpendicular to one axis.
  std::vector<PinholeCamera> cameras;
  for (int i = 0; i < 4; ++i) {
    const Vec3 centre(i, 0.3 * i * i, 0);
    cameras.emplace_back(TestIntrinsics(), LookAt(centre, centre + Vec3(0.3 * i, 0.5 * i - 0.2, 1),
                                                  Vec3(0, -1, 0.3)));
  }
  EXPECT_THROW(FitCameraField(cameras, std::nullopt, NoGrid(4)), InputError);
  EXPECT_THROW(FitCameraField({cameras[0]}, std::nullopt, NoGrid(1)), InputError);
}

}  // namespace
}  // namespace rayset::raysets

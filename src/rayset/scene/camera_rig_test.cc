#include "rayset/scene/camera_rig.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::scene {
namespace {

Vec3 Right(const PinholeCamera& camera) { return camera.world_from_cam().linear().col(0); }

TEST(CameraRigTest, PlanarGridFacesAlongPlusYWithColumnsToTheRight) {
  CameraRigOptions options;
  options.target = Vec3(0, 0, 0.8);
  const CameraRig rig = MakeCameraRig(options);
  ASSERT_EQ(rig.cameras.size(), 16u);
  EXPECT_EQ(rig.surface.kind, FieldSurfaceSpec::Kind::kPlane);
  EXPECT_DOUBLE_EQ(rig.baseline_m, 0.1);
  Vec3 mean = Vec3::Zero();
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const PinholeCamera& camera = rig.cameras[i];
    EXPECT_TRUE(camera.forward().isApprox(Vec3::UnitY()));
    EXPECT_TRUE(Right(camera).isApprox(Vec3::UnitX()));
    EXPECT_NEAR(camera.center().y(), -4, 1e-12);
    EXPECT_EQ(rig.grid[i][0], int(i % 4));
    EXPECT_EQ(rig.grid[i][1], int(i / 4));
    mean += camera.center() / 16;
  }
  EXPECT_TRUE(mean.isApprox(Vec3(0, -4, 0.8)));
  // Column + 1 is 0.1 m to the right; row + 1 is 0.1 m down.
  EXPECT_TRUE((rig.cameras[1].center() - rig.cameras[0].center()).isApprox(Vec3(0.1, 0, 0)));
  EXPECT_TRUE((rig.cameras[4].center() - rig.cameras[0].center()).isApprox(Vec3(0, 0, -0.1)));
  // Held-out cameras sit at the cells' centres.
  ASSERT_EQ(rig.heldout.size(), 9u);
  const Vec3 cell_center = (rig.cameras[0].center() + rig.cameras[1].center() +
                            rig.cameras[4].center() + rig.cameras[5].center()) /
                           4;
  EXPECT_TRUE(rig.heldout[0].center().isApprox(cell_center));
}

TEST(CameraRigTest, InwardCylinderFacesTheAxis) {
  CameraRigOptions options;
  options.surface = CameraRigOptions::Surface::kCylinder;
  options.cols = 5;
  options.rows = 2;
  options.spacing_m = 0.3;
  options.target = Vec3(0.5, 1, 0.7);
  options.distance_m = 3;
  const CameraRig rig = MakeCameraRig(options);
  EXPECT_TRUE(rig.surface.facing_inward);
  EXPECT_DOUBLE_EQ(rig.surface.radius, 3);
  for (const PinholeCamera& camera : rig.cameras) {
    const Vec3 offset = camera.center() - rig.surface.axis_point;
    const Vec3 radial(offset.x(), offset.y(), 0);
    EXPECT_NEAR(radial.norm(), 3, 1e-12);
    EXPECT_TRUE(camera.forward().isApprox(-radial.normalized()));
  }
  // The centre column sits in front of the target looking along +y.
  EXPECT_TRUE(rig.cameras[2].forward().isApprox(Vec3::UnitY()));
  const Vec3 step = rig.cameras[1].center() - rig.cameras[0].center();
  EXPECT_NEAR(step.norm(), rig.baseline_m, 1e-12);
  EXPECT_NEAR(rig.baseline_m, 6 * std::sin(0.05), 1e-12);
  EXPECT_GT(step.dot(Right(rig.cameras[0])), 0) << "column + 1 lies to the right";
  EXPECT_EQ(rig.heldout.size(), 4u);
}

TEST(CameraRigTest, OutwardCylinderFacesAwayWithColumnsStillToTheRight) {
  CameraRigOptions options;
  options.surface = CameraRigOptions::Surface::kCylinder;
  options.inward = false;
  options.cols = 3;
  options.rows = 1;
  options.radius_m = 0.5;
  const CameraRig rig = MakeCameraRig(options);
  EXPECT_FALSE(rig.surface.facing_inward);
  for (const PinholeCamera& camera : rig.cameras) {
    const Vec3 offset = camera.center() - rig.surface.axis_point;
    EXPECT_TRUE(camera.forward().isApprox(Vec3(offset.x(), offset.y(), 0).normalized()));
  }
  EXPECT_TRUE(rig.cameras[1].center().isApprox(Vec3(0, -4, 0)));
  EXPECT_GT((rig.cameras[1].center() - rig.cameras[0].center()).dot(Right(rig.cameras[0])), 0);
  EXPECT_EQ(rig.heldout.size(), 2u);
}

TEST(CameraRigTest, BadOptionsAreRejected) {
  CameraRigOptions options;
  options.cols = 0;
  EXPECT_THROW(MakeCameraRig(options), InputError);
  options = {};
  options.spacing_m = -1;
  EXPECT_THROW(MakeCameraRig(options), InputError);
  options = {};
  options.surface = CameraRigOptions::Surface::kCylinder;
  options.cols = 100;
  options.spacing_m = 1;
  EXPECT_THROW(MakeCameraRig(options), InputError);
}

}  // namespace
}  // namespace rayset::scene

#include "rayset/occm/occm_orbit.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/render/occm_renderer.h"

namespace rayset::occm {
namespace {

TEST(OccmOrbitTest, OrbitStaysOutsideTheCylinderWithinItsHeight) {
  raysets::OccmCylinder cylinder;
  cylinder.radius_m = 0.5;
  cylinder.height_m = 2;
  OrbitOptions options;
  options.frames = 12;
  for (const PinholeCamera& camera : OrbitCameras(cylinder, options)) {
    EXPECT_EQ(render::OccmViewpointProblem(cylinder, camera.center()), "");
    EXPECT_NEAR(std::hypot(camera.center().x(), camera.center().y()), 1.5, 1e-12);
  }
  options.distance_radii = 0.5;
  EXPECT_THROW(OrbitCameras(cylinder, options), InputError);
}

}  // namespace
}  // namespace rayset::occm

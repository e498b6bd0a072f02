#pragma once

#include <string>

#include "rayset/core/ray.h"
#include "rayset/scene/scene.h"

namespace rayset::scene {

// A committed scene and where to look at it from. The viewing convention of the module: the
// world is right-handed with z up; cameras stand on the plane y = view_target.y − distance and
// look along +y (image right = +x, image down = −z).
struct SceneSetup {
  Scene scene;
  // The point a camera grid centres on, and its suggested distance in front of it along −y.
  Vec3 view_target = Vec3::Zero();
  double view_distance_m = 4;
  // One line for logs: what was loaded.
  std::string description;
};

}  // namespace rayset::scene

#pragma once

#include "rayset/scene/scene.h"

namespace rayset::spiral::testing {

// The test object: a sphere of radius 0.5 m about the origin, tessellated finely (48 rings ×
// 96 segments), with a constant albedo and white Blinn-Phong highlights of the given strength,
// lit by two point lights and ambient light.
scene::Scene MakeTestSphereScene(double specular, double shininess = 40);

}  // namespace rayset::spiral::testing

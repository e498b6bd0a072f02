#pragma once

#include <string>

#include "rayset/scene/scene_setup.h"

namespace rayset::scene {

// Where Debian's opencv-doc installs the Stanford bunny.
inline constexpr const char* kOpenCvDocBunnyPath =
    "/usr/share/doc/opencv-doc/examples/viz/data/bunny.ply";

struct DefaultSceneOptions {
  // Stand the bunny (from `bunny_path`) between the other objects when the file exists; the
  // scene is complete without it.
  bool include_bunny = true;
  std::string bunny_path = kOpenCvDocBunnyPath;
  // Replace the floor's and walls' textures by constant colours (for tests of untextured scenes).
  bool textured = true;
  // Set the ball, the red sphere and the box moving (keyframes from −4 s to 12 s, still before
  // and after): the ball rolls left and right along x, the red sphere bounces and drifts, the
  // box slides in depth and turns about z. The bunny, floor and wall stay still.
  bool moving = false;
};

// The built-in scene, made in code (docs/scene.md has a picture). In metres, z up, seen from
// y < 0 looking along +y:
//   0 floor       z = 0, x ∈ [−4, 4], y ∈ [−6, 2.5], checker of 0.25 m cells;
//   1 back wall   y = 2.5, x ∈ [−4, 4], z ∈ [0, 4], fractal noise;
//   2 red sphere  centre (−0.9, 0.6, 0.5), radius 0.5, glossy (Blinn-Phong, s = 80);
//   3 box         centre (0.9, 0.9, 0.45), side 0.9, turned 30° about z, striped;
//   4 blue ball   centre (0.25, −0.7, 0.3), radius 0.3, fine checker, in front of the others;
//   5 bunny       0.7 m tall, base at (0, 1.5, 0), behind the ball (when installed).
// Lit by a directional "sun" travelling along (0.4, 0.6, −1) (shadows fall back and right), a
// point light at (−1.5, −2, 2.5) and a little ambient light. View target (0, 0, 0.8), distance 4.
// At time 0 the moving scene is the still one.
SceneSetup MakeDefaultScene(const DefaultSceneOptions& options = {});

}  // namespace rayset::scene

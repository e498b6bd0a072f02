#pragma once

#include <vector>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/render/camera_field_views.h"

namespace rayset::render {

// A small analytic scene for tests and benchmarks of the camera-field renderers, independent
// of the ray tracer: textured rectangles and spheres with smooth procedural textures, rendered
// by exact ray casting (one sample per pixel centre), with exact depth.
class SyntheticFieldScene {
 public:
  // A rectangle centre ± half_a · a ± half_b · b (a, b unit and perpendicular), textured in its
  // own (a, b) coordinates with spatial frequency `frequency` (cycles per unit).
  void AddRectangle(const Vec3& centre, const Vec3& a, const Vec3& b, double half_a, double half_b,
                    double frequency, int seed);
  // A sphere textured by its surface coordinates.
  void AddSphere(const Vec3& centre, double radius, double frequency, int seed);

  // sRGB-encoded colour in [0, 1] (black where nothing is hit) and the camera-frame depth z
  // (+inf where nothing is hit) of every pixel centre.
  void Render(const PinholeCamera& camera, ImageF* color, ImageF* depth_z) const;

  // Three fronto-parallel textured planes facing −z: a background at z = 12, and rectangles at
  // z = 5 and z = 7.5 partly occluding it (for a planar field on z = 0 looking along +z).
  static SyntheticFieldScene Layers();
  // A textured sphere of radius 1 at the origin in front of a large textured box-like backdrop
  // of four walls at distance 6, for cylindrical fields about the y axis.
  static SyntheticFieldScene Object();

 private:
  struct Rectangle {
    Vec3 centre, a, b;
    double half_a, half_b, frequency;
    int seed;
  };
  struct Sphere {
    Vec3 centre;
    double radius, frequency;
    int seed;
  };
  std::vector<Rectangle> rectangles_;
  std::vector<Sphere> spheres_;
};

// The test fields' pinhole: `width` × 3/4 `width` pixels, square, fx = fy = 3/4 `width` (a
// horizontal field of view of 2 · atan(2/3), about 67°), the principal point at the centre.
Intrinsics SyntheticFieldIntrinsics(int width);

// columns × rows cameras on the plane z = 0 at x = col · spacing, y = row · spacing, looking
// along +z (image x along +x, y along +y).
std::vector<PinholeCamera> PlanarGridCameras(int columns, int rows, double spacing,
                                             const Intrinsics& intrinsics);
// columns cameras per ring around the y axis at `radius`, rows rings `height_step` apart
// (ring r at y = r · height_step, image y along +y), spanning `arc_rad` in angle; inward
// cameras look at the axis.
std::vector<PinholeCamera> CylinderGridCameras(int columns, int rows, double radius, double arc_rad,
                                               double height_step, bool inward,
                                               const Intrinsics& intrinsics);

// Renders every camera of `cameras` and builds the field, with exact disparity maps
// d = f_x · b / z when `with_disparities` (b: the horizontal neighbour distance, as in the
// field's own convention). Grid cells are inferred.
CameraField MakeSyntheticField(const SyntheticFieldScene& scene,
                               const std::vector<PinholeCamera>& cameras, bool with_disparities);

}  // namespace rayset::render

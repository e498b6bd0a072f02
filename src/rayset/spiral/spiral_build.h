#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/raysets/geometry.h"
#include "rayset/scene/scene.h"
#include "rayset/spiral/spiral_object.h"

namespace rayset::spiral {

// A support rectangle (4.2.4): origin + a · a_axis + b · b_axis, a, b ∈ [0, 1], with the object
// on the side opposite its normal a_axis × b_axis, sampled M × N (width_px × height_px) in the
// perpendicular direction.
struct SupportRect {
  raysets::ParametricPlane rectangle;
  int width_px = 0;
  int height_px = 0;
  // The layered depth image's centre of projection (world, in front of the rectangle) for a
  // perspective one; unset: parallel projection along −normal.
  std::optional<Vec3> centre_of_projection;
};

// Gives every rectangle a perspective layered depth image whose centre of projection lies
// `distance_m` in front of the rectangle's centre, along its normal.
void SetPerspectiveCentres(double distance_m, std::vector<SupportRect>* rects);

// The six faces of `bounds` grown by `margin` (a fraction of its diagonal) on every side, normals
// outward, sampled at `pixels_per_m` (each side at least 1 pixel).
std::vector<SupportRect> BoxSupportRects(const scene::Bounds3& bounds, double margin,
                                         double pixels_per_m);

// Reads support rectangles from JSON: {"rectangles": [{"corners": [p0, p1, p2, p3],
// "resolution": [M, N]}, …]}, each corner [x, y, z]; p0 → p1 spans the width, p0 → p3 the
// height, p2 = p1 + p3 − p0, and the normal (p1 − p0) × (p3 − p0) points away from the object.
// An optional "centre_of_projection": [x, y, z] in front of the rectangle makes its layered depth
// image perspective.
// Throws InputError naming the file and the rectangle when it is malformed or not a rectangle.
std::vector<SupportRect> ReadSupportRects(const std::string& path);

// Throws InputError unless every vertex of every mesh of the scene lies behind every rectangle
// (on the side opposite its normal) and projects into it (along −normal, or from the centre of
// projection, which must lie in front): the rectangles must enclose the object.
void CheckEnclosesObject(const std::vector<SupportRect>& rects, const scene::Scene& scene);

// A calibrated photo of the object: its camera and its 8-bit sRGB pixels (RGB).
struct Photo {
  PinholeCamera camera;
  ImageU8 rgb;
};

// `count` photos from directions spread evenly over the whole sphere about the scene's centre
// (a Fibonacci lattice), at `distance_factor` times the radius of its bounding sphere, looking
// at the centre with a field of view that frames the object, ray traced with highlights.
struct PhotoRigOptions {
  int count = 80;
  int width = 256;
  int height = 256;
  double distance_factor = 3;
  // Throws InputError for non-positive values or a distance factor at or below 1.
  void Check() const;
};
std::vector<Photo> RenderPhotosAround(const scene::Scene& scene, const PhotoRigOptions& options);

// The cameras of RenderPhotosAround, without rendering.
std::vector<PinholeCamera> CamerasAround(const scene::Bounds3& bounds,
                                         const PhotoRigOptions& options);

struct BuildOptions {
  // Spiral density k of Eq. 4-4 (the thesis: 1/16 or 1/24), in [1/256, 1/4].
  double k = 1.0 / 24;
  // Most front-facing intersections kept per layered-depth-image pixel (the thesis: 1 or 2).
  int max_layers = 4;
  // The zero-difference colour (4.2.4); negative: half the mean diffuse colour of the object,
  // per channel ("depends on the average brightness of the object's diffuse colors").
  int zero_level = -1;
  // Throws InputError for k outside [1/256, 1/4], max_layers < 1 or zero_level > 255.
  void Check() const;
};

// Creates the spiral textures of the object (4.2.4): layered depth images by ray casting along
// each rectangle's −normal, keeping front-facing hits (by the mesh's winding, oriented so that
// most first hits face the rectangle), diffuse colour the per-channel median over the photos in
// which the point is visible (ray cast towards each photo's centre); then for every spiral
// direction the view-dependent image: colour of the first hit S along the direction d from the
// four photos where S is visible with the highest d · (T_i − S) / |T_i − S| (the thesis's dot
// product with the unit vector towards each photo's centre T_i), three of them weighted by their
// excess over the fourth, minus the diffuse colour from the layered depth image whose normal is
// nearest S's normal, plus the zero-difference colour. Throws InputError when the rectangles do not
// enclose the object or there are no photos.
SpiralObject BuildSpiralObject(const scene::Scene& scene, const std::vector<SupportRect>& rects,
                               const std::vector<Photo>& photos, const BuildOptions& options);

// `count` cameras of `size_px` × `size_px` from random directions about the centre of `bounds`
// (normally distributed, seeded: not the photo rig's Fibonacci lattice) at 2.5 radii of its
// bounding sphere, framing it: views held out from creation, to compare with ray-traced truth.
std::vector<PinholeCamera> HeldOutCameras(const scene::Bounds3& bounds, int count, int size_px,
                                          unsigned seed = 2003);

// The glossy material of MakeShinyObjectScene: a noise albedo between two tones and white
// Blinn-Phong highlights of exponent 60.
scene::Material ShinyMaterial();

// The isolated shiny object the CLI and the evaluations build from a mesh: the mesh stood up
// (its `up_axis` onto +z, 1 m tall, base centred at the origin) with a glossy material (a noise
// albedo between two tones, white Blinn-Phong highlights of exponent 60), lit by two point
// lights and a directional one plus ambient light, no floor.
scene::Scene MakeShinyObjectScene(const std::string& mesh_path, char up_axis = 'y');

}  // namespace rayset::spiral

#pragma once

#include <optional>
#include <vector>

#include "rayset/raysets/geometry.h"
#include "rayset/scene/scene.h"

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

// Throws InputError unless every vertex of every mesh of the scene lies behind every rectangle
// (on the side opposite its normal) and projects into it (along −normal, or from the centre of
// projection, which must lie in front): the rectangles must enclose the object.
void CheckEnclosesObject(const std::vector<SupportRect>& rects, const scene::Scene& scene);

}  // namespace rayset::spiral

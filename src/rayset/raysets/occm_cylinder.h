#pragma once

#include <vector>

#include "rayset/core/camera.h"

namespace rayset::raysets {

// Object centred concentric mosaics (Section 4.1).
//
// The bounding cylinder surrounds the object; in its own frame (origin O at its geometric centre,
// z its axis) every ray starts on the cylinder and travels parallel to the x-y plane. The ray
// (r, α, v) is tangent to the circle of radius |r| at the point r·(cos α, sin α), where r is
// signed: r ∈ [−R, R] covers the lines that pass O on either side, so that r over [−R, R] and α
// over [0, 2π) hold every horizontal line through the cylinder once, in both directions.
struct OccmCylinder {
  // The cylinder's frame in the world: its origin is O, its z axis the cylinder's axis.
  Isometry3 world_from_cylinder = Isometry3::Identity();
  // R, the radius, and the height; the cylinder spans z ∈ [−height/2, height/2] in its frame.
  double radius_m = 1;
  double height_m = 1;

  // Throws InputError unless radius and height are positive and finite and the transform is
  // rigid.
  void Check() const;
};

// The tightest cylinder around `points_world` whose axis has direction `axis_world`: the
// smallest enclosing circle of the points projected along the axis, and their extent along it,
// both grown by `margin` (a fraction; the rays must start outside the object). Throws InputError
// when there are no points, a point is not finite, or the points have no extent.
OccmCylinder BoundingCylinder(const std::vector<Vec3>& points_world, const Vec3& axis_world,
                              double margin = 1e-3);

}  // namespace rayset::raysets

#include "rayset/raysets/occm_cylinder.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "rayset/core/error.h"

namespace rayset::raysets {
namespace {

// The frame of a cylinder with the given axis: z along the axis, x along the world axis least
// aligned with it projected off the axis, so the choice is deterministic.
Mat3 FrameFromAxis(const Vec3& axis) {
  const Vec3 z = axis.normalized();
  Vec3 helper = Vec3::UnitX();
  if (std::abs(z.x()) > std::abs(z.y()) || std::abs(z.x()) > std::abs(z.z())) {
    helper = std::abs(z.y()) < std::abs(z.z()) ? Vec3::UnitY() : Vec3::UnitZ();
  }
  const Vec3 x = (helper - helper.dot(z) * z).normalized();
  Mat3 frame;
  frame.col(0) = x;
  frame.col(1) = z.cross(x);
  frame.col(2) = z;
  return frame;
}

}  // namespace

void OccmCylinder::Check() const {
  CheckInput(std::isfinite(radius_m) && radius_m > 0, "OCCM cylinder radius {} is not positive",
             radius_m);
  CheckInput(std::isfinite(height_m) && height_m > 0, "OCCM cylinder height {} is not positive",
             height_m);
  RigidFromMatrix(world_from_cylinder.matrix(), "OCCM cylinder frame");
}

OccmCylinder BoundingCylinder(const std::vector<Vec3>& points_world, const Vec3& axis_world,
                              double margin) {
  CheckInput(!points_world.empty(), "the object has no points to bound");
  CheckInput(axis_world.allFinite() && axis_world.norm() > 0, "the cylinder axis is zero");
  CheckInput(std::isfinite(margin) && margin >= 0, "cylinder margin {} is negative", margin);
  const Mat3 frame = FrameFromAxis(axis_world);
  std::vector<Vec2> projected;
  projected.reserve(points_world.size());
  double z_min = INFINITY, z_max = -INFINITY;
  Vec2 low = Vec2::Constant(INFINITY), high = Vec2::Constant(-INFINITY);
  for (const Vec3& p : points_world) {
    CheckInput(p.allFinite(), "the object has a point that is not finite");
    const Vec3 local = frame.transpose() * p;
    projected.emplace_back(local.x(), local.y());
    low = low.cwiseMin(projected.back());
    high = high.cwiseMax(projected.back());
    z_min = std::min(z_min, local.z());
    z_max = std::max(z_max, local.z());
  }
  // OpenCV's smallest enclosing circle works in float: about the box's middle, so that only the
  // object's own extent is rounded; the radius is then taken in double over the points, so that
  // the circle encloses every one exactly.
  const Vec2 middle = (low + high) / 2;
  std::vector<cv::Point2f> relative;
  relative.reserve(projected.size());
  for (const Vec2& p : projected)
    relative.emplace_back(float(p.x() - middle.x()), float(p.y() - middle.y()));
  cv::Point2f centre_f;
  float radius_f = 0;
  cv::minEnclosingCircle(relative, centre_f, radius_f);
  const Vec2 centre = middle + Vec2(centre_f.x, centre_f.y);
  double radius = 0;
  for (const Vec2& p : projected) radius = std::max(radius, (p - centre).norm());
  const double scale = std::max({radius, z_max - z_min, 1e-300});
  CheckInput(radius > 1e-9 * scale && z_max - z_min > 1e-9 * scale,
             "the object is flat (radius {} m, height {} m): it has no bounding cylinder", radius,
             z_max - z_min);
  OccmCylinder cylinder;
  cylinder.world_from_cylinder.linear() = frame;
  cylinder.world_from_cylinder.translation() =
      frame * Vec3(centre.x(), centre.y(), (z_min + z_max) / 2);
  cylinder.radius_m = radius * (1 + margin);
  cylinder.height_m = (z_max - z_min) * (1 + margin);
  return cylinder;
}

}  // namespace rayset::raysets

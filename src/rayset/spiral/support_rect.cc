#include "rayset/spiral/support_rect.h"

#include <algorithm>
#include <cmath>

#include "rayset/core/error.h"
#include "rayset/raysets/spiral_texture.h"

namespace rayset::spiral {

std::vector<SupportRect> BoxSupportRects(const scene::Bounds3& bounds, double margin,
                                         double pixels_per_m) {
  CheckInput(!bounds.isEmpty() && margin >= 0 && pixels_per_m > 0,
             "box support rectangles need a non-empty box, margin {} >= 0 and {} px/m > 0", margin,
             pixels_per_m);
  const double grow = margin * bounds.diagonal().norm();
  const Vec3 lo = bounds.min() - Vec3::Constant(grow), hi = bounds.max() + Vec3::Constant(grow);
  const Vec3 size = hi - lo;
  std::vector<SupportRect> rects;
  for (int axis = 0; axis < 3; ++axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      // Face on the +axis side: a × b = +axis; on the −axis side swap the edges.
      Vec3 origin = lo;
      if (side == 0) origin[axis] = hi[axis];
      Vec3 edge_a = Vec3::Zero(), edge_b = Vec3::Zero();
      edge_a[side == 0 ? a : b] = size[side == 0 ? a : b];
      edge_b[side == 0 ? b : a] = size[side == 0 ? b : a];
      SupportRect rect;
      rect.rectangle = {origin, edge_a, edge_b};
      const double width_px = edge_a.norm() * pixels_per_m,
                   height_px = edge_b.norm() * pixels_per_m;
      CheckInput(std::max(width_px, height_px) <= raysets::kMaxSpiralTextureSide,
                 "{} px/m makes a {:.0f} x {:.0f} px rectangle, beyond the limit of {} px a side",
                 pixels_per_m, width_px, height_px, raysets::kMaxSpiralTextureSide);
      rect.width_px = std::max(1, int(std::lround(width_px)));
      rect.height_px = std::max(1, int(std::lround(height_px)));
      rects.push_back(rect);
    }
  }
  return rects;
}

void SetPerspectiveCentres(double distance_m, std::vector<SupportRect>* rects) {
  CheckInput(std::isfinite(distance_m) && distance_m > 0,
             "perspective centre distance {} m must be positive", distance_m);
  for (SupportRect& rect : *rects)
    rect.centre_of_projection = rect.rectangle.At(0.5, 0.5) + distance_m * rect.rectangle.normal();
}

void CheckEnclosesObject(const std::vector<SupportRect>& rects, const scene::Scene& scene) {
  CheckInput(!rects.empty(), "no support rectangles");
  const double tolerance = 1e-6 * std::max(1.0, scene.bounds().diagonal().norm());
  for (std::size_t r = 0; r < rects.size(); ++r) {
    const raysets::ParametricPlane& rect = rects[r].rectangle;
    const Vec3 normal = rect.normal();
    const double a2 = rect.a_axis.squaredNorm(), b2 = rect.b_axis.squaredNorm();
    const std::optional<Vec3>& centre = rects[r].centre_of_projection;
    const double centre_height = centre ? normal.dot(*centre - rect.origin) : 1;
    CheckInput(centre_height > tolerance,
               "support rectangle {}: the centre of projection lies {:.4g} m behind it, it must "
               "lie in front",
               r, -centre_height);
    for (const scene::TriangleMesh& mesh : scene.meshes()) {
      for (const Vec3& v : mesh.vertices) {
        const double in_front = normal.dot(v - rect.origin);
        // The vertex's point on the rectangle's plane along its layered-depth-image ray.
        const Vec3 on_plane =
            centre ? Vec3(*centre + centre_height / (centre_height - in_front) * (v - *centre)) : v;
        const Vec3 offset = on_plane - rect.origin;
        const double a = rect.a_axis.dot(offset) / a2, b = rect.b_axis.dot(offset) / b2;
        const double slack = tolerance / std::sqrt(std::min(a2, b2));
        CheckInput(
            in_front <= tolerance && a >= -slack && a <= 1 + slack && b >= -slack && b <= 1 + slack,
            "support rectangle {} does not enclose the object: vertex ({:.4g}, {:.4g}, "
            "{:.4g}) lies {:.4g} m in front of it at rectangle coordinates ({:.3g}, {:.3g})",
            r, v.x(), v.y(), v.z(), std::max(0.0, in_front), a, b);
      }
    }
  }
}

}  // namespace rayset::spiral

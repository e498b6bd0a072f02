#include "rayset/raysets/strip.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/raysets/geometry.h"
#include "rayset/raysets/json_fields.h"

namespace rayset::raysets {

StripImage::StripImage(std::shared_ptr<const StripPath> path, Lattice lattice)
    : path_(std::move(path)), lattice_(std::move(lattice)) {
  CheckInput(path_ != nullptr, "strip image: needs a camera path");
  CheckInput(lattice_.dimension() == 2, "strip image: lattice must be 2D (u, v), not {}D",
             lattice_.dimension());
  CheckAngleAxis(lattice_.axis(0), "strip image");
}

StripImage StripImage::FromJson(const nlohmann::json& json) {
  return StripImage(StripPathFromJson(ReadObject(json, "path", kType)),
                    ReadLattice(json, 2, kType));
}

Taxonomy StripImage::ClassTaxonomy() {
  return {2,
          true,
          {"multiple centres of projection", "multiple-centre-of-projection image (strip camera)"},
          {ReconstructionFamily::kDepthWarping},
          {"forward", "backward"}};
}

Ray StripImage::Support(const Params& u) const {
  // Eq. 3-9: S = (C(u), Θ(d(u) + v·k(u)), Φ(d(u) + v·k(u))).
  return Ray(path_->Center(u[0]), path_->Direction(u[0]) + u[1] * path_->StripDirection(u[0]));
}

std::optional<Params> StripImage::Reverse(const Ray& ray) const {
  const LatticeAxis& axis = lattice_.axis(0);
  const Vec3& direction = ray.direction;
  double low = 0, high = 0;
  if (axis.periodic) {
    low = axis.first + 0.5 * (axis.count - 1) * axis.step - std::numbers::pi;
    high = low + 2 * std::numbers::pi;
  } else {
    const double last = axis.Value(axis.count - 1);
    low = std::min(axis.first, last) - std::abs(axis.step);
    high = std::max(axis.first, last) + std::abs(axis.step);
  }
  // The offset of C(u) from the ray's line, perpendicular to it.
  const auto offset = [&](double u) {
    const Vec3 w = path_->Center(u) - ray.origin;
    return Vec3(w - w.dot(direction) * direction);
  };

  // Scan for local minima of the distance, then refine each by Gauss-Newton on the offset.
  const int scan = std::max(64, 4 * axis.count);
  std::vector<double> distance2(scan + 1);
  for (int i = 0; i <= scan; ++i)
    distance2[i] = offset(low + (high - low) * i / scan).squaredNorm();
  std::optional<Params> best;
  double best_error = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= scan; ++i) {
    if ((i > 0 && distance2[i] > distance2[i - 1]) || (i < scan && distance2[i] > distance2[i + 1]))
      continue;
    double u = low + (high - low) * i / scan;
    for (int iteration = 0; iteration < 100; ++iteration) {
      const Vec3 velocity = path_->CenterDerivative(u);
      const Vec3 jacobian = velocity - velocity.dot(direction) * direction;
      const double jj = jacobian.squaredNorm();
      if (jj == 0) break;
      const double du = -jacobian.dot(offset(u)) / jj;
      u += du;
      if (std::abs(du) <= 1e-15 * (1 + std::abs(u))) break;
    }
    if (!std::isfinite(u) || (!axis.periodic && (u < low || u > high))) continue;
    const Vec3 center = path_->Center(u);
    const double distance = offset(u).norm() / std::max(1.0, (center - ray.origin).norm());
    // direction = a d(u) + b k(u) + c n(u), n ⟂ d, k: c is the angle out of the strip's fan.
    const Vec3 d = path_->Direction(u), k = path_->StripDirection(u);
    Mat3 basis;
    basis << d, k, d.cross(k).normalized();
    const Vec3 x = basis.inverse() * direction;
    if (x.x() <= 0 || distance > kReverseAngleTolerance_rad ||
        std::abs(x.z()) > kReverseAngleTolerance_rad)
      continue;
    const double error = distance + std::abs(x.z());
    if (error >= best_error) continue;
    best_error = error;
    best = Params(2);
    (*best) << (axis.periodic ? WrapAngleToAxis(u, axis) : u), x.y() / x.x();
  }
  return best;
}

nlohmann::json StripImage::ToJson() const {
  return {{"type", kType}, {"path", path_->ToJson()}, {"lattice", LatticeToJson(lattice_)}};
}

}  // namespace rayset::raysets

#include "rayset/raysets/perspective.h"

#include <cmath>

#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/raysets/json_fields.h"

namespace rayset::raysets {

PerspectiveImage::PerspectiveImage(const Vec3& center, const Vec3& d, const Vec3& p, const Vec3& q,
                                   Lattice lattice)
    : center_(center), d_(d), p_(p), q_(q), lattice_(std::move(lattice)) {
  CheckInput(center.allFinite() && d.allFinite() && p.allFinite() && q.allFinite(),
             "perspective image: centre and d, p, q must be finite");
  Mat3 pqd;
  pqd << p, q, d;
  const double scale = p.norm() * q.norm() * d.norm();
  CheckInput(scale > 0 && std::abs(pqd.determinant()) > 1e-12 * scale,
             "perspective image: d, p, q must be independent (det [p q d] = {:.3g})",
             pqd.determinant());
  pqd_inverse_ = pqd.inverse();
  CheckInput(lattice_.dimension() == 2, "perspective image: lattice must be 2D (s, t), not {}D",
             lattice_.dimension());
}

PerspectiveImage PerspectiveImage::FromCamera(const PinholeCamera& camera) {
  const Intrinsics& k = camera.intrinsics();
  CheckInput(!k.has_distortion(),
             "perspective image: camera has lens distortion (k1={} k2={} p1={} p2={}); "
             "undistort the image first, Eq. 3-4 is distortion-free",
             k.k1, k.k2, k.p1, k.p2);
  const Mat3& world_from_cam = camera.world_from_cam().linear();
  return PerspectiveImage(camera.center(), world_from_cam * Vec3(-k.cx / k.fx, -k.cy / k.fy, 1),
                          world_from_cam * Vec3(1 / k.fx, 0, 0),
                          world_from_cam * Vec3(0, 1 / k.fy, 0), PixelLattice(k.width, k.height));
}

Lattice PerspectiveImage::PixelLattice(int width, int height) {
  return Lattice({{"s", width, 0.5, 1.0, false}, {"t", height, 0.5, 1.0, false}});
}

PerspectiveImage PerspectiveImage::FromJson(const nlohmann::json& json) {
  return PerspectiveImage(ReadVec3(json, "center", kType), ReadVec3(json, "d", kType),
                          ReadVec3(json, "p", kType), ReadVec3(json, "q", kType),
                          ReadLattice(json, 2, kType));
}

Taxonomy PerspectiveImage::ClassTaxonomy() {
  return {2,
          true,
          {"planar image", "single centre of projection", "perspective image"},
          {ReconstructionFamily::kPlenopticSampling, ReconstructionFamily::kDepthWarping,
           ReconstructionFamily::kTextureMapping, ReconstructionFamily::kSceneMorphing},
          {"backward", "forward"}};
}

Ray PerspectiveImage::Support(const Params& u) const {
  // Eq. 3-4: S = (C, Θ(d + s·p + t·q), Φ(d + s·p + t·q)).
  return Ray(center_, d_ + u[0] * p_ + u[1] * q_);
}

std::optional<Params> PerspectiveImage::Reverse(const Ray& ray) const {
  // direction = λ (d + s·p + t·q) with λ > 0: solve for (λs, λt, λ).
  const Vec3 x = pqd_inverse_ * ray.direction;
  if (x.z() <= 1e-12 * x.norm()) return std::nullopt;
  Params u(2);
  u << x.x() / x.z(), x.y() / x.z();
  return u;
}

nlohmann::json PerspectiveImage::ToJson() const {
  return {{"type", kType},       {"center", Vec3ToJson(center_)},
          {"d", Vec3ToJson(d_)}, {"p", Vec3ToJson(p_)},
          {"q", Vec3ToJson(q_)}, {"lattice", LatticeToJson(lattice_)}};
}

}  // namespace rayset::raysets

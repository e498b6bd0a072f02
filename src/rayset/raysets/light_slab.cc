#include "rayset/raysets/light_slab.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/raysets/json_fields.h"

namespace rayset::raysets {

LightSlab::LightSlab(const ParametricPlane& uv_plane, const ParametricPlane& st_plane,
                     Lattice lattice)
    : uv_plane_(uv_plane), st_plane_(st_plane), lattice_(std::move(lattice)) {
  uv_plane_.Check("light slab UV plane");
  st_plane_.Check("light slab ST plane");
  const Vec3 n_uv = uv_plane_.normal();
  const double offset = n_uv.dot(st_plane_.origin - uv_plane_.origin);
  const bool same_plane = n_uv.cross(st_plane_.normal()).norm() < 1e-12 &&
                          std::abs(offset) <= 1e-12 * (1 + st_plane_.origin.norm());
  CheckInput(!same_plane, "light slab: the UV and ST planes must differ");
  CheckInput(lattice_.dimension() == 4, "light slab: lattice must be 4D (u, v, s, t), not {}D",
             lattice_.dimension());
}

LightSlab LightSlab::FromJson(const nlohmann::json& json) {
  return LightSlab(ParametricPlane::FromJson(ReadObject(json, "uv_plane", kType), kType),
                   ParametricPlane::FromJson(ReadObject(json, "st_plane", kType), kType),
                   ReadLattice(json, 4, kType));
}

Taxonomy LightSlab::ClassTaxonomy() {
  return {4,
          true,
          {"4D continuous rayset", "light slab (two-plane parameterisation)"},
          {ReconstructionFamily::kPlenopticSampling, ReconstructionFamily::kDepthWarping},
          {"backward", "forward"}};
}

Ray LightSlab::Support(const Params& u) const {
  // Eq. 3-10: S = (F(u, v), Θ(G(s, t) − F(u, v)), Φ(G(s, t) − F(u, v))).
  const Vec3 start = uv_plane_.At(u[0], u[1]);
  return Ray(start, st_plane_.At(u[2], u[3]) - start);
}

std::optional<Params> LightSlab::Reverse(const Ray& ray) const {
  const std::optional<ParametricPlane::Hit> uv = uv_plane_.Intersect(ray.origin, ray.direction);
  const std::optional<ParametricPlane::Hit> st = st_plane_.Intersect(ray.origin, ray.direction);
  if (!uv || !st || st->lambda <= uv->lambda) return std::nullopt;
  Params u(4);
  u << uv->a, uv->b, st->a, st->b;
  return u;
}

nlohmann::json LightSlab::ToJson() const {
  return {{"type", kType},
          {"uv_plane", uv_plane_.ToJson()},
          {"st_plane", st_plane_.ToJson()},
          {"lattice", LatticeToJson(lattice_)}};
}

}  // namespace rayset::raysets

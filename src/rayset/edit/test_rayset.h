#pragma once

#include <nlohmann/json.hpp>

#include "rayset/core/rayset.h"

namespace rayset::edit::testing {

// A parallel image for the tests (Eq. 3-6 with F(u, v) = (u, v, 0) and the view along +z):
// sample (u, v) is the ray from (u, v, 0) along +z.
class ParallelTestRayset final : public Rayset {
 public:
  explicit ParallelTestRayset(Lattice lattice) : lattice_(std::move(lattice)) {}
  std::string type() const override { return "parallel_test"; }
  const Lattice& lattice() const override { return lattice_; }
  Ray Support(const Params& u) const override { return Ray(Vec3(u[0], u[1], 0), Vec3::UnitZ()); }
  std::optional<Params> Reverse(const Ray&) const override { return std::nullopt; }
  bool has_reverse() const override { return false; }
  Taxonomy taxonomy() const override { return {}; }
  nlohmann::json ToJson() const override { return {}; }

 private:
  Lattice lattice_;
};

}  // namespace rayset::edit::testing

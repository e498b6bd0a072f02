#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "rayset/core/lattice.h"
#include "rayset/core/ray.h"
#include "rayset/core/taxonomy.h"

namespace rayset {

// A rayset (Eq. 3-3): a support function S: U → rays over a sampling lattice of the parameter
// space U. What was sampled, A: U → T, is stored beside it in an AttributeStore indexed by the
// lattice's linear sample index. Implementations live in raysets/, one file each.
//
// This interface is for construction, tests and the CLI; per-pixel loops call the concrete
// types directly.
class Rayset {
 public:
  virtual ~Rayset() = default;

  // The representation's name, as stored in files: "perspective", "light_slab", …
  virtual std::string type() const = 0;
  virtual const Lattice& lattice() const = 0;
  int dimension() const { return lattice().dimension(); }

  // S(U): the ray with parameters `u` (any point of U, not only lattice samples).
  virtual Ray Support(const Params& u) const = 0;

  // The backward technique's reverse mapping of S, under the representation's assumption (free
  // space for light slabs and parallel images: a ray is the same wherever along its line it
  // starts). Returns nullopt when the ray has no parameters in this rayset (it misses a plane or
  // points away from it) or the representation has no reverse mapping (has_reverse() false).
  virtual std::optional<Params> Reverse(const Ray& ray) const = 0;
  virtual bool has_reverse() const { return true; }

  virtual Taxonomy taxonomy() const = 0;
  // The support function's parameters and lattice, enough for raysets::FromJson to rebuild it.
  virtual nlohmann::json ToJson() const = 0;

  // The forward technique's enumeration: calls `visit` for every lattice sample in order.
  void ForEachSample(
      const std::function<void(std::int64_t index, const Params& u, const Ray& ray)>& visit) const;
};

}  // namespace rayset

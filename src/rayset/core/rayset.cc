#include "rayset/core/rayset.h"

namespace rayset {

void Rayset::ForEachSample(
    const std::function<void(std::int64_t index, const Params& u, const Ray& ray)>& visit) const {
  const Lattice& grid = lattice();
  for (std::int64_t index = 0; index < grid.size(); ++index) {
    const Params u = grid.ParamsAt(index);
    visit(index, u, Support(u));
  }
}

}  // namespace rayset

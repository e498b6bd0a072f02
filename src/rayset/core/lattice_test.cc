#include "rayset/core/lattice.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset {
namespace {

TEST(LatticeTest, FlattenAndUnflattenAreInverse) {
  const Lattice lattice({{"u", 3, 0, 1}, {"v", 4, 10, -2}, {"s", 5, 0.5, 0.25}});
  EXPECT_EQ(lattice.size(), 60);
  for (std::int64_t i = 0; i < lattice.size(); ++i) {
    EXPECT_EQ(lattice.Flatten(lattice.Unflatten(i)), i);
    const Params u = lattice.ParamsAt(i);
    const Params k = lattice.ContinuousIndex(u);
    const std::vector<int> indices = lattice.Unflatten(i);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(k[d], indices[d], 1e-12);
  }
}

TEST(LatticeTest, PeriodicAxisWraps) {
  const LatticeAxis angle{"alpha", 8, 0, 2 * M_PI / 8, true};
  EXPECT_NEAR(angle.Index(-M_PI / 4), 7, 1e-12);
  EXPECT_NEAR(angle.Index(2 * M_PI + M_PI / 4), 1, 1e-12);
}

TEST(LatticeTest, RejectsEmptyAxes) {
  EXPECT_THROW(Lattice({{"u", 0, 0, 1}}), InputError);
  EXPECT_THROW(Lattice({{"u", 3, 0, 0}}), InputError);
  EXPECT_THROW(Lattice(std::vector<LatticeAxis>{}), InputError);
}

}  // namespace
}  // namespace rayset

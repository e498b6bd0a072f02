#include "rayset/render/tile_max_map.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace rayset::render {
namespace {

TEST(TileMaxMap, BoundsEveryValueWithinATileOfEveryPixel) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> value(-5, 40);
  std::uniform_int_distribution<int> kind(0, 30);
  ImageF map(37, 29, 1);  // not a multiple of the tile size
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) {
      const int k = kind(rng);
      map.at(x, y) = k == 0   ? std::numeric_limits<float>::quiet_NaN()
                     : k == 1 ? std::numeric_limits<float>::infinity()
                              : value(rng);
    }
  const TileMaxMap bound(map);
  constexpr int t = TileMaxMap::kTileSize;
  for (int y = 0; y < map.height(); ++y)
    for (int x = 0; x < map.width(); ++x) {
      for (int ny = std::max(0, y - t); ny <= std::min(map.height() - 1, y + t); ++ny)
        for (int nx = std::max(0, x - t); nx <= std::min(map.width() - 1, x + t); ++nx) {
          const float v = map.at(nx, ny);
          if (std::isnan(v)) continue;
          ASSERT_GE(bound.Near(x, y), v) << x << "," << y << " vs " << nx << "," << ny;
        }
    }
}

TEST(TileMaxMap, AllNanTilesGiveMinusInfinity) {
  ImageF map(16, 16, 1, std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(TileMaxMap(map).Near(3, 3), -std::numeric_limits<float>::infinity());
}

}  // namespace
}  // namespace rayset::render

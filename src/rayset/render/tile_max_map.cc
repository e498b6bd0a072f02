#include "rayset/render/tile_max_map.h"

#include <algorithm>
#include <limits>

namespace rayset::render {

TileMaxMap::TileMaxMap(const ImageF& map) {
  const int tiles_x = (map.width() + kTileSize - 1) / kTileSize;
  const int tiles_y = (map.height() + kTileSize - 1) / kTileSize;
  constexpr float kNone = -std::numeric_limits<float>::infinity();
  std::vector<float> tiles(std::size_t(tiles_x) * tiles_y, kNone);
  for (int y = 0; y < map.height(); ++y) {
    const float* row = map.row(y);
    float* tile_row = tiles.data() + std::size_t(y / kTileSize) * tiles_x;
    for (int x = 0; x < map.width(); ++x) {
      // `a > b ? a : b` keeps the running maximum when the value is NaN.
      float& m = tile_row[x / kTileSize];
      m = row[x] > m ? row[x] : m;
    }
  }
  tiles_x_ = tiles_x;
  maxima_.assign(tiles.size(), kNone);
  for (int ty = 0; ty < tiles_y; ++ty)
    for (int tx = 0; tx < tiles_x; ++tx) {
      float m = kNone;
      for (int ny = std::max(0, ty - 1); ny <= std::min(tiles_y - 1, ty + 1); ++ny)
        for (int nx = std::max(0, tx - 1); nx <= std::min(tiles_x - 1, tx + 1); ++nx)
          m = std::max(m, tiles[std::size_t(ny) * tiles_x + nx]);
      maxima_[std::size_t(ty) * tiles_x + tx] = m;
    }
}

}  // namespace rayset::render

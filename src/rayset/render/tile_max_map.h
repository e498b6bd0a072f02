#pragma once

#include <vector>

#include "rayset/core/image.h"

namespace rayset::render {

// An upper bound on a one-channel map near any pixel: the maximum over square tiles of
// kTileSize pixels, widened by one tile each way. It lets a search along a line skip
// kTileSize one-pixel steps at once wherever the line's own values stay above every value
// the map holds there (disparity searching, 6.3.1). NaN entries are left out of the maxima
// (they can never make a crossing); +inf entries are kept, so no step next to one is skipped.
class TileMaxMap {
 public:
  static constexpr int kTileSize = 8;

  TileMaxMap() = default;
  explicit TileMaxMap(const ImageF& map);

  bool empty() const { return maxima_.empty(); }
  // An upper bound on every value of the map at pixels whose indices differ from pixel (x, y)'s
  // by at most kTileSize in both x and y; (x, y) must lie inside the map.
  float Near(int x, int y) const {
    // Unsigned: the division by the tile size is one shift.
    return maxima_[std::size_t(unsigned(y) / kTileSize) * tiles_x_ +
                   std::size_t(unsigned(x) / kTileSize)];
  }

 private:
  int tiles_x_ = 0;
  std::vector<float> maxima_;
};

}  // namespace rayset::render

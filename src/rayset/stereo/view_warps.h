#pragma once

#include <array>
#include <vector>

#include "rayset/core/camera.h"

namespace rayset::stereo {

// A pixel of a view, possibly outside its image (F'_t ⊇ F_t, §5.1.1).
using PixelIndex = std::array<int, 2>;

// The warping functions w^{s,t}: F_s × D → F'_t (§5.1.1) of views that share an image plane and
// sit on an integer lattice in it: view s has the lattice position o_s = (column, row) in units
// of the disparity baseline (the distance between two horizontally adjacent views), and
//   w^{s,t}(p, d) = p − d · (o_t − o_s),
// d the stereo disparity in pixels between horizontally adjacent views. These warps are
// one-to-one, w^{s,t}(w^{t,s}(p, d), d) = p, and transitive, w^{s,t}(w^{r,s}(p, d), d) =
// w^{r,t}(p, d), for every integer d, so a match H_p^d is the same set of pixels from whichever of
// its pixels it is built.
class ViewWarps {
 public:
  ViewWarps() = default;
  // Throws InputError for an empty set, a non-positive image size or two views at one position.
  ViewWarps(std::vector<PixelIndex> positions, int width, int height);

  int num_views() const { return int(positions_.size()); }
  int width() const { return width_; }
  int height() const { return height_; }
  const PixelIndex& position(int view) const { return positions_[view]; }

  PixelIndex Warp(int s, int t, int x, int y, int disparity_px) const {
    return {x - disparity_px * (positions_[t][0] - positions_[s][0]),
            y - disparity_px * (positions_[t][1] - positions_[s][1])};
  }
  bool Inside(const PixelIndex& p) const {
    return p[0] >= 0 && p[1] >= 0 && p[0] < width_ && p[1] < height_;
  }

 private:
  std::vector<PixelIndex> positions_;
  int width_ = 0;
  int height_ = 0;
};

// The lattice of a planar camera field (§6.1, Eq. 6-2): cameras with the same intrinsics
// (no distortion, fx = fy), the same orientation, and centres in one plane parallel to the
// image plane, spaced on a square grid. The baseline is the smallest distance between two
// horizontally separated centres (or, in a single column, vertically separated ones); every
// centre must lie within 1 % of a baseline from a lattice point. Throws InputError naming the
// first camera that breaks one of these conditions.
struct PlanarFieldLattice {
  ViewWarps warps;
  double baseline = 0;  // in the cameras' world units
};
PlanarFieldLattice PlanarFieldLatticeFromCameras(const std::vector<PinholeCamera>& cameras);

// Views whose grid cells [col, row] were given (or fitted) and whose lattice positions come
// from their cameras must agree up to one shift of the whole grid. Throws InputError naming the
// first view whose cell contradicts the position of its camera centre.
void CheckLatticeCells(const ViewWarps& warps, const std::vector<std::array<int, 2>>& cells);

}  // namespace rayset::stereo

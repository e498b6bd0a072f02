#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "rayset/spiral/spiral_object.h"

namespace rayset::spiral {

// A triangle of an LdiSurface: three layers at three corners of a cell. The corners of cell
// (x, y) are the centres of pixels 0 = (x, y), 1 = (x + 1, y), 2 = (x, y + 1), 3 = (x + 1, y + 1);
// the triangle spans the three corners other than `omitted`, over the half of the cell on their
// side of the diagonal that does not touch `omitted`; `layer` lists them in ascending corner order.
struct LdiTriangle {
  std::array<std::uint32_t, 3> layer{};
  std::uint8_t omitted = 0;
};

// The surface that the layers of a layered depth image sample, as a mesh over the grid of pixel
// centres: the (width − 1) × (height − 1) cells between four neighbouring centres hold the
// triangles between layers of neighbouring pixels that lie on one surface. A viewing ray meets the
// sampled surface where it crosses a triangle: no layer is widened into a box around its sample,
// which would grow every silhouette by the box's size, and no gap opens between the samples of an
// inclined surface. The mesh ends half-way between a pixel with the surface and one without, so it
// stays inside the outline of the object's part this texture samples; the other textures, which
// see that part more frontally, supply the outline.
struct LdiSurface {
  int cells_x = 0, cells_y = 0;
  // Triangles of cell c = x + y · cells_x are [offsets[c], offsets[c + 1]).
  std::vector<std::uint32_t> offsets;
  std::vector<LdiTriangle> triangles;
};

struct LdiSurfaceOptions {
  // Two layers of neighbouring pixels lie on one surface when their depths differ by at most
  // tan(max_inclination_deg) times the distance of the pixels' centres, plus one depth code
  // (quantisation): surfaces inclined to the rectangle by more are left to another texture. The
  // six faces of a box see every normal within 54.7° of one face's; 75° leaves a band where two
  // textures overlap, and joins no two surfaces more than 3.7 pixels apart in depth.
  double max_inclination_deg = 75;
  // Throws InputError outside (0, 90).
  void Check() const;
};

// The triangles of `ldi`, whose pixels are `pitch_x_m` × `pitch_y_m` on its rectangle. In each
// cell, the layers of the four corners are grouped by depth (each corner's layer nearest a
// group's first, if joined to it); a group whose four corners are joined pairwise gives two
// triangles, split along the diagonal whose ends differ less in depth, one with three joined
// corners gives one.
LdiSurface TriangulateLayers(const LayeredDepthImage& ldi, double pitch_x_m, double pitch_y_m,
                             const LdiSurfaceOptions& options = {});

// The weights of the triangle's corners (in the order of `layer`) at (u, v) ∈ [0, 1]² of the cell,
// on the triangle's half: the linear interpolation over it.
std::array<double, 3> TriangleWeights(const LdiTriangle& triangle, double u, double v);
// The same interpolation of `values` at the corners as an affine function of the cell's (u, v):
// {c, a, b} with value c + a u + b v.
std::array<double, 3> TrianglePlane(const LdiTriangle& triangle,
                                    const std::array<double, 3>& values);

}  // namespace rayset::spiral

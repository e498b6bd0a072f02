#pragma once

#include <string>
#include <utility>
#include <vector>

#include "rayset/core/lattice.h"
#include "rayset/edit/distortion_filter.h"
#include "rayset/edit/reshading_filter.h"

namespace rayset::edit {

// A filter as the command line names it: "NAME" or "NAME:key=value,key=value,…". A value is a
// number or a list of numbers separated by spaces ("color=1 0 0").
struct FilterSpec {
  std::string text;  // as given, for messages
  std::string name;
  std::vector<std::pair<std::string, std::string>> params;  // in the order given
};

// Throws InputError (one line, quoting `text`) for an empty name, a parameter that is not
// key=value, or a key given twice. Names and keys are checked by the factories below.
FilterSpec ParseFilterSpec(const std::string& text);

// The distortion filters by name, with their parameters:
//   random           k, seed  Eq. 3-13                default k: 2 mean sample steps
//   wide-angle       k        Eq. 3-14 (4D only)      default k: 0.75 · span(u) / span(s)
//   ripple-h         k, lambda  Eq. 3-15              default k: span(s) / 64,
//                                                     lambda: span(t) / 12π (six periods)
//   ripple-v         k, lambda  Eq. 3-16 (4D only)    default k: span(v) / 4, lambda as ripple-h
//   ripple-circular  k, lambda  Eq. 3-17              default k: span(s) / 100,
//                                                     lambda: span(s) / 16π (eight periods)
//   warp             grid, dx, dy  Eq. 3-12 (2D only) the velocity field F on a grid of
//                                                     "NX NY" nodes spanning the lattice, dx
//                                                     and dy NX·NY numbers each, row by row
//                                                     (required; bilinear between nodes)
// span(a) is the extent of the lattice's axis a. On a light slab the axes are (u, v, s, t); on
// a 2D rayset (an image) ripple-h and ripple-circular act on its two axes as on (s, t), and the
// circular ripple is centred on the middle of the lattice in both cases. On a 3D rayset
// (r, α, v), concentric mosaics, ripple-h acts on (α, v). Other dimensions take the random
// filter only.
const std::vector<std::string>& DistortionFilterNames();
// Throws InputError for an unknown name or parameter key, listing the known ones.
void CheckDistortionFilterSpec(const FilterSpec& spec);
// Also throws InputError for a bad value or a filter that does not apply to the lattice's
// dimension.
DistortionFilterPtr MakeDistortionFilter(const FilterSpec& spec, const Lattice& lattice);

// The re-shading filters by name, with their parameters:
//   gamma                gamma (default 2.2)
//   brightness-contrast  brightness (default 0), contrast (default 1)
//   color-matrix         m: 9 numbers, row-major (required)
//   lut                  values: at least 2 numbers (required)
//   paint                <axis>=LO HI for any axes of the lattice (others unbounded),
//                        color=R G B (default 1 0 0), opacity (default 0.5)
//   cut                  <axis>=LO HI …, background=R G B (default 0 0 0)
//   relight              position=X Y Z (required), color=R G B (default 1 1 1),
//                        ambient (default 0.5)
const std::vector<std::string>& ReshadingFilterNames();
// Throws InputError for an unknown name or a key that no lattice could accept.
void CheckReshadingFilterSpec(const FilterSpec& spec);
ReshadingFilterPtr MakeReshadingFilter(const FilterSpec& spec, const Lattice& lattice);

}  // namespace rayset::edit

#pragma once

#include <cstdint>
#include <vector>

#include "rayset/core/image.h"
#include "rayset/morph/morph_regions.h"

namespace rayset::morph {

using ImageI32 = Image<std::int32_t>;

// Region visibility of 4.3.1 by a scanline algorithm: labels each pixel of a width × height
// frame with the index of the region of highest priority whose interior holds the pixel's centre
// (i + 0.5, j + 0.5), or −1 where none does. Equal priorities go to the lower index. An edge
// table and an active edge list give each row's crossings, so the cost is that of the edges
// crossing each row plus the pixels, not regions × pixels. Polygons may extend beyond the frame.
ImageI32 AssignRegionsByScanline(const std::vector<PolygonWithHoles>& shapes,
                                 const std::vector<int>& priorities, int width, int height);

}  // namespace rayset::morph

#pragma once

#include <string>
#include <vector>

#include "rayset/spiral/support_rect.h"

namespace rayset::spiral {

// Reads support rectangles from JSON: {"rectangles": [{"corners": [p0, p1, p2, p3],
// "resolution": [M, N]}, …]}, each corner [x, y, z]; p0 → p1 spans the width, p0 → p3 the
// height, p2 = p1 + p3 − p0, and the normal (p1 − p0) × (p3 − p0) points away from the object.
// An optional "centre_of_projection": [x, y, z] in front of the rectangle makes its layered depth
// image perspective.
// Throws InputError naming the file and the rectangle when it is malformed or not a rectangle.
std::vector<SupportRect> ReadSupportRects(const std::string& path);

}  // namespace rayset::spiral

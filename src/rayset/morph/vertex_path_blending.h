#pragma once

#include "rayset/morph/morph_regions.h"

namespace rayset::morph {

// Intrinsic shape blending of Sederberg, Gao, Wang and Mu [157], for region outlines whose
// motion is more than a translation (4.3.1). The polygon at t is built from its edges: each
// turning angle and edge length is interpolated linearly between `a` and `b`, the first edge's
// direction turns by the shorter way, and the lengths are then changed as little as possible to
// close the polygon — minimising Σ S_i² / k_i with k_i = max(|L_i^a − L_i^b|, 10⁻³ mean length),
// so edges whose length does not change keep it — by Lagrange multipliers in closed form. The
// centroid of the vertices moves linearly. A rigid motion thus gives rigid in-betweens, where
// the vertex-wise linear blend shrinks a rotating polygon. Throws InputError when the polygons
// differ in vertex count or have fewer than 3 vertices.
Polygon2 BlendPolygonVertexPaths(const Polygon2& a, const Polygon2& b, double t);

}  // namespace rayset::morph

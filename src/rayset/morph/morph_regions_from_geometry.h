#pragma once

#include <string>
#include <utility>
#include <vector>

#include "rayset/core/camera.h"
#include "rayset/morph/morph_regions.h"

namespace rayset::morph {

// A planar polygon of a scene whose geometry is known, in world coordinates (metres).
struct ScenePolygon {
  std::string name;
  std::vector<Vec3> vertices;
  // Segments (p, q) on the polygon, which become the region's control features (4.3.1).
  std::vector<std::pair<Vec3, Vec3>> features;
};

// Morph regions made from known geometry instead of drawn by hand (4.3.1, 4.3.2). Each polygon,
// projected into `views.front()` (image A) and `views.back()` (image B) with its vertices in the
// same order, is one region, its features projected likewise. Depth order: wherever two projected
// polygons overlap at a pixel centre of one of `views` (A, B and any in-between views given for the
// order only), the one whose plane is nearer along that pixel's ray is in front. Priorities follow
// this order (front highest), and each region goes one layer below the deepest layer of the regions
// in front of it that overlap it, so a region that covers another in some view lies in an upper
// layer (4.3.3). Layers are named "depth 0", "depth 1", … front first; all fill from both
// references, as the surfaces are rigid. Throws InputError for a vertex behind a view, a polygon
// whose outline is mirrored between A and B (it faces away from one of them, and the
// orientation-preserving segment maps of Beier–Neely cannot follow a mirror image), two polygons
// each in front of the other somewhere (they cross, or the order has a cycle), and what
// ValidateMorphRegions rejects.
MorphRegions MorphRegionsFromPolygons(const std::vector<ScenePolygon>& polygons,
                                      const std::vector<PinholeCamera>& views);

}  // namespace rayset::morph

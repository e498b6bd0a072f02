#pragma once

#include "rayset/core/ray.h"
#include "rayset/scene/triangle_mesh.h"

namespace rayset::scene {

// How a mesh file is stood in a z-up world: its own up axis is turned onto +z, it is scaled to
// a height, turned about z and set down with the centre of its base at `base_center`.
struct MeshPlacement {
  // The mesh's own up axis: 'x', 'y' (PLY and OBJ files usually) or 'z'.
  char up_axis = 'y';
  // Height of the placed mesh, in metres.
  double height_m = 1.0;
  // World position of the centre of the bottom of its bounding box.
  Vec3 base_center = Vec3::Zero();
  // Turn about world z after standing it up, in degrees (counter-clockwise seen from above).
  double yaw_deg = 0;

  // Throws InputError for an unknown axis or a height that is not positive.
  void Check() const;
};

// Applies `placement` to `mesh` in place. Throws InputError for a flat mesh (no height along its
// up axis).
void PlaceMesh(const MeshPlacement& placement, TriangleMesh* mesh);

}  // namespace rayset::scene

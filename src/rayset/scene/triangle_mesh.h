#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "rayset/core/ray.h"

namespace rayset::scene {

using Bounds3 = Eigen::AlignedBox3d;

// An indexed triangle mesh in world (or its file's) coordinates, with optional per-vertex unit
// normals (for smooth shading) and texture coordinates.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<Eigen::Vector3i> triangles;
  // Empty, or one per vertex.
  std::vector<Vec3> normals;
  std::vector<Vec2> uvs;

  // Throws InputError naming `what` when the mesh has no triangles, an index out of range,
  // non-finite vertices, or attribute arrays of the wrong length.
  void Check(const std::string& what) const;
  Bounds3 bounds() const;
  // Applies a similarity transform x → scale · rotation · x + translation (normals rotate).
  void Transform(const Mat3& rotation, double scale, const Vec3& translation);
  // Area-weighted vertex normals from the faces (replaces `normals`).
  void ComputeVertexNormals();
};

// A sphere of radius `radius_m` about `center`, tessellated into `rings` × `segments` quads
// (2 · rings · segments triangles, less the poles' degenerate halves) and displaced along the
// normal by `amplitude` · the sum of three low-frequency sinusoids: a bumpy test object whose
// triangle count is set by its tessellation.
TriangleMesh MakeDisplacedSphere(const Vec3& center, double radius_m, int rings, int segments,
                                 double amplitude);

}  // namespace rayset::scene

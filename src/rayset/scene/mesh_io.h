#pragma once

#include <string>

#include "rayset/scene/triangle_mesh.h"

namespace rayset::scene {

// Reads a triangle mesh with assimp (PLY, OBJ, and the other formats it knows): all meshes of
// the file merged into one, in the file's coordinates, polygons triangulated, with the file's
// normals or, where it has none, smooth ones computed; texture coordinates when present.
// Throws InputError naming the file when it is missing, unreadable, or holds no triangles.
TriangleMesh LoadMesh(const std::string& path);

// Writes `mesh` as a Wavefront OBJ file (vertices, normals when it has them, triangles) at full
// double precision, through an AtomicFile: what LoadMesh reads back. Throws InputError when the
// file cannot be written.
void WriteObjMesh(const std::string& path, const TriangleMesh& mesh);

}  // namespace rayset::scene

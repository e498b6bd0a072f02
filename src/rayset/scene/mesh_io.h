#pragma once

#include <string>

#include "rayset/scene/triangle_mesh.h"

namespace rayset::scene {

// Reads a triangle mesh with assimp (PLY, OBJ, and the other formats it knows): all meshes of
// the file merged into one, in the file's coordinates, polygons triangulated, with the file's
// normals or, where it has none, smooth ones computed; texture coordinates when present.
// Throws InputError naming the file when it is missing, unreadable, or holds no triangles.
TriangleMesh LoadMesh(const std::string& path);

}  // namespace rayset::scene

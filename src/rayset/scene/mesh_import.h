#pragma once

#include <string>

#include "rayset/scene/triangle_mesh.h"

namespace rayset::scene {

// assimp, reached through a module (librayset_mesh_import.so, loaded on first use:
// core/module_loader.h) so that commands that read no mesh file do not load and relocate it.
struct MeshImport {
  // Reads every triangle of the file at `path` into `mesh` (vertices, triangles, the file's
  // normals where every part has them, texture coordinates where every part has them): false,
  // with assimp's reason in *error, when it cannot read the file.
  bool (*read)(const std::string& path, TriangleMesh* mesh, std::string* error);
};

// Loads the module on the first call (thread-safe). Throws Error when it cannot be loaded.
const MeshImport& LoadMeshImport();

}  // namespace rayset::scene

// The one symbol the module exports.
extern "C" const rayset::scene::MeshImport* rayset_mesh_import();

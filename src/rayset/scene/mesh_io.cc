#include "rayset/scene/mesh_io.h"

#include <filesystem>

#include "rayset/core/error.h"
#include "rayset/core/module_loader.h"
#include "rayset/scene/mesh_import.h"

namespace rayset::scene {

const MeshImport& LoadMeshImport() {
  using Entry = const MeshImport* (*)();
  static const MeshImport* const import = reinterpret_cast<Entry>(
      LoadModuleSymbol(RAYSET_MESH_IMPORT_MODULE, "rayset_mesh_import", "reading mesh files"))();
  return *import;
}

TriangleMesh LoadMesh(const std::string& path) {
  std::error_code error;
  CheckInput(std::filesystem::is_regular_file(path, error), "mesh {}: no such file", path);
  TriangleMesh mesh;
  std::string reason;
  CheckInput(LoadMeshImport().read(path, &mesh, &reason), "mesh {}: cannot be read ({})", path,
             reason);
  // Normals that assimp could not give for every part are recomputed for all.
  if (mesh.normals.size() != mesh.vertices.size()) mesh.ComputeVertexNormals();
  for (Vec3& n : mesh.normals)
    if (!n.allFinite()) n = Vec3::UnitZ();
  mesh.Check("mesh " + path);
  return mesh;
}

}  // namespace rayset::scene

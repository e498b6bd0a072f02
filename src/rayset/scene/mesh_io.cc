#include "rayset/scene/mesh_io.h"

#include <filesystem>

#include <fmt/format.h>

#include "rayset/core/error.h"
#include "rayset/core/io/atomic_file.h"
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

void WriteObjMesh(const std::string& path, const TriangleMesh& mesh) {
  mesh.Check("mesh for " + path);
  std::string text =
      fmt::format("# {} vertices, {} triangles\n", mesh.vertices.size(), mesh.triangles.size());
  for (const Vec3& v : mesh.vertices) text += fmt::format("v {} {} {}\n", v.x(), v.y(), v.z());
  for (const Vec3& n : mesh.normals) text += fmt::format("vn {} {} {}\n", n.x(), n.y(), n.z());
  const bool normals = !mesh.normals.empty();
  for (const Eigen::Vector3i& t : mesh.triangles) {
    // OBJ indices count from 1.
    const int a = t[0] + 1, b = t[1] + 1, c = t[2] + 1;
    text += normals ? fmt::format("f {}//{} {}//{} {}//{}\n", a, a, b, b, c, c)
                    : fmt::format("f {} {} {}\n", a, b, c);
  }
  WriteFileAtomically(path, text);
}

}  // namespace rayset::scene

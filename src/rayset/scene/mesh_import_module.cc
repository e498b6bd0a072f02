// The module behind mesh_import.h: the only code that links assimp.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "rayset/scene/mesh_import.h"

namespace rayset::scene {
namespace {

bool Read(const std::string& path, TriangleMesh* mesh, std::string* error) {
  Assimp::Importer importer;
  // Points and lines are dropped: only triangles are ray traced.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                aiProcess_SortByPType | aiProcess_PreTransformVertices);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    *error = importer.GetErrorString();
    return false;
  }
  bool all_have_uvs = true;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    all_have_uvs = all_have_uvs && scene->mMeshes[m]->HasTextureCoords(0);
  }
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    if (!(part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const int base = int(mesh->vertices.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      mesh->vertices.emplace_back(p.x, p.y, p.z);
      if (part->HasNormals()) {
        const aiVector3D& n = part->mNormals[v];
        mesh->normals.emplace_back(Vec3(n.x, n.y, n.z).normalized());
      }
      if (all_have_uvs) {
        const aiVector3D& uv = part->mTextureCoords[0][v];
        mesh->uvs.emplace_back(uv.x, uv.y);
      }
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh->triangles.emplace_back(base + int(face.mIndices[0]), base + int(face.mIndices[1]),
                                   base + int(face.mIndices[2]));
    }
  }
  return true;
}

constexpr MeshImport kMeshImport{Read};

}  // namespace
}  // namespace rayset::scene

extern "C" const rayset::scene::MeshImport* rayset_mesh_import() {
  return &rayset::scene::kMeshImport;
}

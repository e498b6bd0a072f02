#include "rayset/scene/scene_objects.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "rayset/core/error.h"

namespace rayset::scene {

int FindObject(const Scene& scene, const std::string& name_or_id) {
  const auto& objects = scene.objects();
  std::string names;
  std::vector<int> meshes;
  for (std::size_t id = 0; id < objects.size(); ++id) {
    names += fmt::format("{}{} '{}'", id == 0 ? "" : ", ", id, objects[id].name);
    if (objects[id].kind == Scene::ObjectKind::kMesh) meshes.push_back(int(id));
    if (!name_or_id.empty() &&
        (objects[id].name == name_or_id || std::to_string(id) == name_or_id)) {
      return int(id);
    }
  }
  CheckInput(name_or_id.empty(), "the scene has no object '{}' (objects: {})", name_or_id, names);
  CheckInput(meshes.size() == 1, "the scene has {} meshes; name the object (objects: {})",
             meshes.size(), names);
  return meshes[0];
}

const TriangleMesh& ObjectMesh(const Scene& scene, int object_id, const std::string& purpose) {
  CheckInput(object_id >= 0 && object_id < int(scene.objects().size()),
             "object {} is not in the scene ({} objects)", object_id, scene.objects().size());
  const Scene::Object& object = scene.objects()[object_id];
  CheckInput(object.kind == Scene::ObjectKind::kMesh, "object {} ('{}') is not a mesh; {}",
             object_id, object.name, purpose);
  return scene.meshes()[object.index];
}

Scene IsolateMeshObject(const Scene& scene, int object_id, const std::string& purpose,
                        const Material* material) {
  const TriangleMesh& mesh = ObjectMesh(scene, object_id, purpose);
  const Scene::Object& object = scene.objects()[object_id];
  Scene isolated;
  isolated.AddMesh(mesh, material ? *material : object.material, object.name);
  for (const Light& light : scene.lights()) isolated.AddLight(light);
  isolated.SetAmbient(scene.ambient());
  isolated.Commit();
  return isolated;
}

int CountBoundaryEdges(const TriangleMesh& mesh) {
  // Merge vertices at the same position, up to rounding (files and tessellations often split
  // them at seams): positions are compared on a grid of 10⁻⁷ of the mesh's size.
  const double cell = 1e-7 * std::max(mesh.bounds().diagonal().norm(), 1e-300);
  std::map<std::array<std::int64_t, 3>, int> unique;
  std::vector<int> canonical(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vec3 p = mesh.vertices[v] / cell;
    const std::array<std::int64_t, 3> key = {std::llround(p.x()), std::llround(p.y()),
                                             std::llround(p.z())};
    canonical[v] = unique.emplace(key, int(unique.size())).first->second;
  }
  std::map<std::pair<int, int>, int> edges;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) {
      const int a = canonical[t[e]], b = canonical[t[(e + 1) % 3]];
      if (a != b) ++edges[{std::min(a, b), std::max(a, b)}];
    }
  }
  return int(
      std::count_if(edges.begin(), edges.end(), [](const auto& edge) { return edge.second == 1; }));
}

}  // namespace rayset::scene

#include "rayset/scene/scene_loader.h"

#include <algorithm>
#include <filesystem>

#include "rayset/core/error.h"
#include "rayset/scene/default_scene.h"
#include "rayset/scene/mesh_io.h"
#include "rayset/scene/scene_json.h"

namespace rayset::scene {

namespace {

// The mesh in clay under a sun and a point light placed from its bounds, and a view framing
// it; what both ways of showing a mesh share.
void AddLitMesh(TriangleMesh mesh, const std::string& name, SceneSetup* setup) {
  const Bounds3 box = mesh.bounds();
  const double extent = box.sizes().maxCoeff();
  Scene& scene = setup->scene;
  Material clay;
  clay.diffuse = Texture::Noise(Vec3(0.5, 0.42, 0.34), Vec3(0.85, 0.8, 0.7), 0.05 * extent, 3);
  clay.specular = Vec3::Constant(0.1);
  clay.shininess = 30;
  scene.AddMesh(std::move(mesh), clay, name);
  scene.AddLight(Light::Directional(Vec3(0.4, 0.6, -1), Vec3::Constant(2.4)));
  scene.AddLight(Light::Point(box.center() + extent * Vec3(-1.5, -2.5, 2),
                              Vec3::Constant(6 * extent * extent)));
  scene.SetAmbient(Vec3::Constant(0.1));
  scene.Commit();
  setup->view_target = box.center();
  setup->view_distance_m = 1.5 + 2.5 * extent;
}

}  // namespace

SceneSetup MakeMeshScene(TriangleMesh mesh, const MeshPlacement& placement,
                         const std::string& name) {
  PlaceMesh(placement, &mesh);
  const Bounds3 box = mesh.bounds();
  const double extent = box.sizes().maxCoeff();
  SceneSetup setup;
  Scene& scene = setup.scene;
  // Floor and wall reach well beyond the mesh, scaled with it.
  const double half_width = 4 * extent, wall_y = box.max().y() + extent;
  Rectangle floor;
  floor.corner = Vec3(box.center().x() - half_width, box.min().y() - 6 * extent, box.min().z());
  floor.edge_u = Vec3(2 * half_width, 0, 0);
  floor.edge_v = Vec3(0, wall_y - floor.corner.y(), 0);
  Material floor_material;
  floor_material.diffuse =
      Texture::Checker(Vec3(0.75, 0.72, 0.66), Vec3(0.18, 0.2, 0.25), 0.25 * extent);
  scene.AddRectangle(floor, floor_material, "floor");
  Rectangle wall;
  wall.corner = Vec3(floor.corner.x(), wall_y, box.min().z());
  wall.edge_u = Vec3(0, 0, 4 * extent);
  wall.edge_v = Vec3(2 * half_width, 0, 0);
  Material wall_material;
  wall_material.diffuse =
      Texture::Noise(Vec3(0.25, 0.32, 0.5), Vec3(0.85, 0.78, 0.6), 0.4 * extent, 5);
  scene.AddRectangle(wall, wall_material, "back wall");
  AddLitMesh(std::move(mesh), name, &setup);
  setup.description = "mesh " + name;
  return setup;
}

SceneSetup MakeMeshSceneAsIs(TriangleMesh mesh, const std::string& name) {
  SceneSetup setup;
  AddLitMesh(std::move(mesh), name, &setup);
  setup.description = "mesh " + name + " as is";
  return setup;
}

SceneSetup LoadScene(const std::string& spec, char mesh_up_axis, MeshStaging staging) {
  const bool builtin = spec.empty() || spec == "default" || spec == "moving";
  std::string extension = std::filesystem::path(spec).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  CheckInput(staging == MeshStaging::kOnFloor || (!builtin && extension != ".json"),
             "showing a scene as is applies to mesh files, not to '{}'",
             builtin ? (spec.empty() ? "default" : spec) : spec);
  if (builtin) {
    DefaultSceneOptions options;
    options.moving = spec == "moving";
    return MakeDefaultScene(options);
  }
  if (extension == ".json") return ReadSceneJson(spec);
  if (staging == MeshStaging::kAsIs) return MakeMeshSceneAsIs(LoadMesh(spec), spec);
  MeshPlacement placement;
  placement.up_axis = mesh_up_axis;
  placement.Check();
  return MakeMeshScene(LoadMesh(spec), placement, spec);
}

}  // namespace rayset::scene

#include "rayset/spiral/shiny_object.h"

#include <utility>

#include "rayset/scene/mesh_io.h"
#include "rayset/scene/mesh_placement.h"

namespace rayset::spiral {

scene::Material ShinyMaterial() {
  scene::Material material;
  material.diffuse = scene::Texture::Noise(Vec3(0.75, 0.45, 0.2), Vec3(0.3, 0.45, 0.7), 0.25, 3);
  material.specular = Vec3::Constant(0.35);
  material.shininess = 60;
  return material;
}

scene::Material MatteMaterial() {
  scene::Material material = ShinyMaterial();
  material.specular = Vec3::Zero();
  return material;
}

scene::Scene MakeMeshObjectScene(const std::string& mesh_path, char up_axis,
                                 const scene::Material& material) {
  scene::TriangleMesh mesh = scene::LoadMesh(mesh_path);
  scene::MeshPlacement placement;
  placement.up_axis = up_axis;
  placement.height_m = 1.0;
  scene::PlaceMesh(placement, &mesh);
  scene::Scene scene;
  scene.AddMesh(std::move(mesh), material, "object");
  scene.AddLight(scene::Light::Point(Vec3(2.5, -3, 3), Vec3::Constant(30)));
  scene.AddLight(scene::Light::Point(Vec3(-3, 1.5, 2), Vec3::Constant(15)));
  scene.AddLight(scene::Light::Directional(Vec3(0.3, 0.6, -1), Vec3::Constant(1.2)));
  scene.SetAmbient(Vec3::Constant(0.12));
  scene.Commit();
  return scene;
}

}  // namespace rayset::spiral

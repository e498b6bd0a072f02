#include "rayset/spiral/spiral_test_scene.h"

namespace rayset::spiral::testing {

scene::Scene MakeTestSphereScene(double specular, double shininess) {
  scene::Material material;
  material.diffuse = scene::Texture::Constant(Vec3(0.6, 0.4, 0.25));
  material.specular = Vec3::Constant(specular);
  material.shininess = shininess;
  scene::Scene scene;
  scene.AddMesh(scene::MakeDisplacedSphere(Vec3::Zero(), 0.5, 48, 96, 0), material, "sphere");
  scene.AddLight(scene::Light::Point(Vec3(2, -2, 2.5), Vec3::Constant(20)));
  scene.AddLight(scene::Light::Point(Vec3(-2.5, 1, -1), Vec3::Constant(10)));
  scene.SetAmbient(Vec3::Constant(0.15));
  scene.Commit();
  return scene;
}

}  // namespace rayset::spiral::testing

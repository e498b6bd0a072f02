#include "rayset/scene/default_scene.h"

#include <filesystem>
#include <numbers>
#include <utility>
#include <vector>

#include "rayset/scene/mesh_io.h"
#include "rayset/scene/mesh_placement.h"

namespace rayset::scene {
namespace {

Material Matte(const Texture& texture) {
  Material material;
  material.diffuse = texture;
  return material;
}

Rectangle MakeRectangle(const Vec3& corner, const Vec3& edge_u, const Vec3& edge_v) {
  Rectangle rectangle;
  rectangle.corner = corner;
  rectangle.edge_u = edge_u;
  rectangle.edge_v = edge_v;
  return rectangle;
}

// The moving scene's keys: times in s, translations in m from the object's rest place, angles
// in degrees; all zero at time 0, so the scene at time 0 is the still one.
struct Key {
  double time_s;
  Vec3 translation_m;
  double angle_deg;
};

Motion MakeMotion(const std::vector<Key>& keys, const Vec3& axis) {
  std::vector<MotionKey> motion_keys;
  for (const Key& key : keys)
    motion_keys.push_back(
        {key.time_s, key.translation_m, axis, key.angle_deg * std::numbers::pi / 180});
  return Motion(std::move(motion_keys));
}

// The ball (radius 0.3 m) rolls along x without slipping: it turns about +y by Δx / r.
Motion RollingBall() {
  std::vector<Key> keys;
  for (const auto& [time_s, x_m] : std::vector<std::pair<double, double>>{{-4, -0.9},
                                                                          {-1.5, 0.3},
                                                                          {0, 0},
                                                                          {1.3, 0.55},
                                                                          {2.9, -0.6},
                                                                          {4.2, 0.2},
                                                                          {6, -0.75},
                                                                          {8.5, 0.6},
                                                                          {10, -0.2},
                                                                          {12, 0.4}})
    keys.push_back({time_s, Vec3(x_m, 0, 0), x_m / 0.3 * 180 / std::numbers::pi});
  return MakeMotion(keys, Vec3::UnitY());
}

// The red sphere bounces (floor contact at height 0) at irregular heights and drifts in x, y.
Motion BouncingSphere() {
  return MakeMotion({{-4, Vec3(0.2, 0, 0), 0},       {-3.3, Vec3(0.15, -0.05, 0.55), 0},
                     {-2.7, Vec3(0.1, -0.1, 0), 0},  {-1.9, Vec3(0, 0, 0.7), 0},
                     {-1.2, Vec3(-0.1, 0.05, 0), 0}, {-0.55, Vec3(-0.05, 0.05, 0.45), 0},
                     {0, Vec3::Zero(), 0},           {0.75, Vec3(0.05, -0.1, 0.75), 0},
                     {1.4, Vec3(0.15, -0.2, 0), 0},  {1.9, Vec3(0.2, -0.2, 0.35), 0},
                     {2.5, Vec3(0.25, -0.15, 0), 0}, {3.3, Vec3(0.15, -0.05, 0.65), 0},
                     {4, Vec3(0.05, 0.05, 0), 0},    {4.6, Vec3(0, 0.05, 0.5), 0},
                     {5.3, Vec3(-0.1, 0, 0), 0},     {6.2, Vec3(-0.15, -0.1, 0.8), 0},
                     {7, Vec3(-0.2, -0.15, 0), 0},   {7.6, Vec3(-0.1, -0.1, 0.4), 0},
                     {8.3, Vec3(0, 0, 0), 0},        {9.1, Vec3(0.1, 0.05, 0.7), 0},
                     {9.8, Vec3(0.15, 0.05, 0), 0},  {10.5, Vec3(0.1, 0, 0.5), 0},
                     {11.2, Vec3(0.05, 0, 0), 0},    {12, Vec3(0, 0, 0.3), 0}},
                    Vec3::UnitZ());
}

// The box slides back and forth in depth (y) and turns about its vertical axis.
Motion SlidingBox() {
  return MakeMotion({{-4, Vec3(0, 0.4, 0), -70},
                     {-1, Vec3(0, -0.2, 0), -20},
                     {0, Vec3::Zero(), 0},
                     {2, Vec3(0, 0.45, 0), 35},
                     {4.5, Vec3(0, -0.3, 0), 95},
                     {7, Vec3(0, 0.3, 0), 40},
                     {9.5, Vec3(0, -0.25, 0), 110},
                     {12, Vec3(0, 0.2, 0), 60}},
                    Vec3::UnitZ());
}

}  // namespace

SceneSetup MakeDefaultScene(const DefaultSceneOptions& options) {
  SceneSetup setup;
  Scene& scene = setup.scene;
  const Vec3 floor_light(0.75, 0.72, 0.66), floor_dark(0.18, 0.2, 0.25);
  scene.AddRectangle(MakeRectangle(Vec3(-4, -6, 0), Vec3(8, 0, 0), Vec3(0, 8.5, 0)),
                     Matte(options.textured ? Texture::Checker(floor_light, floor_dark, 0.25)
                                            : Texture::Constant(floor_light)),
                     "floor");
  const Vec3 wall_a(0.25, 0.32, 0.5), wall_b(0.85, 0.78, 0.6);
  scene.AddRectangle(
      MakeRectangle(Vec3(-4, 2.5, 0), Vec3(0, 0, 4), Vec3(8, 0, 0)),
      Matte(options.textured ? Texture::Noise(wall_a, wall_b, 0.4, 5) : Texture::Constant(wall_b)),
      "back wall");

  Material glossy = Matte(Texture::Constant(Vec3(0.65, 0.08, 0.06)));
  glossy.specular = Vec3::Constant(0.6);
  glossy.shininess = 80;
  const int red_sphere = scene.AddSphere({Vec3(-0.9, 0.6, 0.5), 0.5}, glossy, "red sphere");

  Box box;
  box.center = Vec3(0.9, 0.9, 0.45);
  box.half_size_m = Vec3::Constant(0.45);
  box.world_from_box =
      Eigen::AngleAxisd(30 * std::numbers::pi / 180, Vec3::UnitZ()).toRotationMatrix();
  const int box_id = scene.AddBox(
      box,
      Matte(Texture::Stripes(Vec3(0.9, 0.75, 0.2), Vec3(0.15, 0.45, 0.3), 0.18, Vec3(1, 1, 0))),
      "box");

  Material ball = Matte(Texture::Checker(Vec3(0.1, 0.25, 0.7), Vec3(0.85, 0.85, 0.9), 0.08));
  ball.specular = Vec3::Constant(0.15);
  ball.shininess = 30;
  const int blue_ball = scene.AddSphere({Vec3(0.25, -0.7, 0.3), 0.3}, ball, "blue ball");
  if (options.moving) {
    scene.SetMotion(red_sphere, BouncingSphere());
    scene.SetMotion(box_id, SlidingBox());
    scene.SetMotion(blue_ball, RollingBall());
  }

  std::error_code error;
  if (options.include_bunny && std::filesystem::is_regular_file(options.bunny_path, error)) {
    TriangleMesh bunny = LoadMesh(options.bunny_path);
    MeshPlacement placement;
    placement.up_axis = 'y';
    placement.height_m = 0.7;
    placement.base_center = Vec3(0, 1.5, 0);
    placement.yaw_deg = 20;
    PlaceMesh(placement, &bunny);
    Material clay = Matte(Texture::Noise(Vec3(0.55, 0.45, 0.35), Vec3(0.85, 0.8, 0.7), 0.05, 3));
    clay.specular = Vec3::Constant(0.08);
    clay.shininess = 20;
    scene.AddMesh(std::move(bunny), clay, "bunny");
  }

  scene.AddLight(Light::Directional(Vec3(0.4, 0.6, -1), Vec3::Constant(2.4)));
  scene.AddLight(Light::Point(Vec3(-1.5, -2, 2.5), Vec3(7, 6.5, 6)));
  scene.SetAmbient(Vec3::Constant(0.1));
  scene.Commit();

  setup.view_target = Vec3(0, 0, 0.8);
  setup.view_distance_m = 4;
  setup.description = std::string(options.moving ? "moving " : "") +
                      (scene.objects().size() == 6 ? "built-in scene with the bunny"
                                                   : "built-in scene (bunny not installed)");
  return setup;
}

}  // namespace rayset::scene

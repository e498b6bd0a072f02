#include "rayset/scene/scene_json.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/scene/scene_loader.h"

namespace rayset::scene {
namespace {

std::string TempDir() {
  const auto dir = std::filesystem::temp_directory_path() / "rayset_scene_json_test";
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string ErrorOf(const std::string& path) {
  try {
    ReadSceneJson(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n";

TEST(SceneJsonTest, ReadsMotionKeys) {
  const std::string path = Write("moving.json", R"({
    "objects": [
      {"type": "sphere", "center": [0, 4, 0], "radius": 0.5, "motion": [
        {"time": 0},
        {"time": 2, "translation": [1, 0, 0], "axis": [0, 0, 2], "angle_deg": 90}]}
    ]
  })");
  SceneSetup setup = ReadSceneJson(path);
  ASSERT_TRUE(setup.scene.has_motion());
  setup.scene.SetTime(1);
  // Halfway: moved by 0.5 m along x, turned 45° about z through the centre.
  const Isometry3 pose = setup.scene.WorldFromRest(0);
  EXPECT_LT((pose * Vec3(0, 4, 0) - Vec3(0.5, 4, 0)).norm(), 1e-12);
  EXPECT_LT((pose.linear() * Vec3::UnitX() - Vec3(1, 1, 0).normalized()).norm(), 1e-12);
}

TEST(SceneJsonTest, BadMotionIsNamed) {
  const std::string path = Write("bad_motion.json", R"({"objects": [
    {"type": "sphere", "center": [0, 4, 0], "radius": 0.5,
     "motion": [{"time": 1}, {"time": 0.5}]}]})");
  EXPECT_EQ(ErrorOf(path), "scene " + path +
                               ": scene.objects[0].motion: motion key 1: time 0.5 s must be "
                               "later than the previous key's 1 s");
  const std::string no_time = Write("no_time.json", R"({"objects": [
    {"type": "sphere", "center": [0, 4, 0], "radius": 0.5, "motion": [{"translation": [0, 0, 1]}]}]})");
  EXPECT_EQ(ErrorOf(no_time),
            "scene " + no_time + ": scene.objects[0].motion[0]: missing key 'time'");
}

TEST(SceneJsonTest, ReadsEveryObjectLightAndView) {
  Write("triangle.obj", kTriangleObj);
  const std::string path = Write("scene.json", R"({
    "ambient": 0.1,
    "view": {"target": [0, 0, 0.5], "distance": 3},
    "lights": [
      {"type": "directional", "direction": [0, 1, -1], "irradiance": [2, 2, 2]},
      {"type": "point", "position": [0, -2, 3], "intensity": 10}
    ],
    "objects": [
      {"type": "rectangle", "name": "floor", "corner": [-2, -2, 0], "edge_u": [4, 0, 0],
       "edge_v": [0, 4, 0],
       "material": {"diffuse": {"type": "checker", "colors": [0.2, [0.9, 0.9, 0.8]], "size": 0.5}}},
      {"type": "sphere", "center": [0, 0, 0.5], "radius": 0.5,
       "material": {"diffuse": [0.7, 0.1, 0.1], "specular": 0.5, "shininess": 80}},
      {"type": "box", "center": [1, 0.5, 0.25], "size": [0.5, 0.5, 0.5], "yaw_deg": 30,
       "material": {"diffuse": {"type": "stripes", "colors": [0, 1], "period": 0.1}}},
      {"type": "mesh", "path": "triangle.obj", "up": "z", "height": 0.4, "position": [-1, 0, 0],
       "material": {"diffuse": {"type": "noise", "colors": [0.3, 0.6], "size": 0.1}}}
    ]
  })");
  const SceneSetup setup = ReadSceneJson(path);
  ASSERT_EQ(setup.scene.objects().size(), 4u);
  EXPECT_EQ(setup.scene.objects()[0].name, "floor");
  EXPECT_EQ(setup.scene.lights().size(), 2u);
  EXPECT_TRUE(setup.scene.ambient().isApprox(Vec3::Constant(0.1)));
  EXPECT_TRUE(setup.view_target.isApprox(Vec3(0, 0, 0.5)));
  EXPECT_EQ(setup.view_distance_m, 3);
  EXPECT_NEAR(setup.scene.meshes()[0].bounds().sizes().z(), 0.4, 1e-12);
  const SurfaceHit hit = setup.scene.Intersect(Ray(Vec3(0, -3, 0.5), Vec3::UnitY()));
  EXPECT_EQ(hit.object_id, 1);
  EXPECT_NEAR(hit.distance, 2.5, 1e-12);
}

TEST(SceneJsonTest, BadInputNamesTheFileAndTheKey) {
  EXPECT_NE(ErrorOf("/nonexistent/scene.json").find("/nonexistent/scene.json"), std::string::npos);
  EXPECT_NE(ErrorOf(Write("broken.json", "{\"objects\": [")).find("malformed JSON"),
            std::string::npos);
  const std::string no_radius =
      ErrorOf(Write("no_radius.json", R"({"objects": [{"type": "sphere", "center": [0, 0, 0]}]})"));
  EXPECT_NE(no_radius.find("scene.objects[0]"), std::string::npos) << no_radius;
  EXPECT_NE(no_radius.find("radius"), std::string::npos) << no_radius;
  const std::string unknown = ErrorOf(Write("unknown.json", R"({"objects": [{"type": "torus"}]})"));
  EXPECT_NE(unknown.find("torus"), std::string::npos) << unknown;
  const std::string negative = ErrorOf(Write(
      "negative.json", R"({"objects": [{"type": "sphere", "center": [0, 0, 0], "radius": -1}]})"));
  EXPECT_NE(negative.find("objects[0]"), std::string::npos) << negative;
  const std::string no_mesh =
      ErrorOf(Write("no_mesh.json", R"({"objects": [{"type": "mesh", "path": "missing.obj"}]})"));
  EXPECT_NE(no_mesh.find("missing.obj"), std::string::npos) << no_mesh;
  EXPECT_NE(ErrorOf(Write("empty.json", R"({"objects": []})")).find("empty"), std::string::npos);
}

TEST(SceneLoaderTest, DispatchesOnTheArgument) {
  EXPECT_GE(LoadScene("default").scene.objects().size(), 5u);
  EXPECT_GE(LoadScene("").scene.objects().size(), 5u);
  const SceneSetup mesh = LoadScene(Write("loader_triangle.obj", kTriangleObj), 'z');
  ASSERT_EQ(mesh.scene.objects().size(), 3u) << "floor, wall and the mesh";
  EXPECT_NEAR(mesh.scene.meshes()[0].bounds().sizes().z(), 1.0, 1e-12);
  EXPECT_NEAR(mesh.scene.meshes()[0].bounds().min().z(), 0.0, 1e-12);
  EXPECT_THROW(LoadScene("/nonexistent/model.obj"), InputError);
  EXPECT_THROW(LoadScene(Write("up.obj", kTriangleObj), 'w'), InputError);
}

}  // namespace
}  // namespace rayset::scene

#include "rayset/scene/scene_objects.h"

#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/core/input_error_message.h"

namespace rayset::scene {
namespace {

// A floor sphere (top at z = −2), then a ball mesh named "ball", under one point light.
Scene BallOnSphere() {
  Scene scene;
  scene.AddSphere({Vec3(0, 0, -10), 8}, Material(), "floor");
  scene.AddMesh(MakeDisplacedSphere(Vec3::Zero(), 1.0, 8, 16, 0.05), Material(), "ball");
  scene.AddLight(Light::Point(Vec3(0, 0, 5), Vec3::Constant(3)));
  scene.SetAmbient(Vec3::Constant(0.2));
  scene.Commit();
  return scene;
}

TEST(SceneObjectsTest, FindsAnObjectByNameIdOrAsTheOnlyMesh) {
  const Scene scene = BallOnSphere();
  EXPECT_EQ(FindObject(scene, "ball"), 1);
  EXPECT_EQ(FindObject(scene, "0"), 0);
  EXPECT_EQ(FindObject(scene, ""), 1);
  EXPECT_EQ(InputErrorMessage([&] { FindObject(scene, "teapot"); }),
            "the scene has no object 'teapot' (objects: 0 'floor', 1 'ball')");
}

TEST(SceneObjectsTest, AnEmptyNameIsAmbiguousWithTwoMeshes) {
  Scene scene;
  scene.AddMesh(MakeDisplacedSphere(Vec3::Zero(), 1.0, 8, 16, 0), Material(), "a");
  scene.AddMesh(MakeDisplacedSphere(Vec3(3, 0, 0), 1.0, 8, 16, 0), Material(), "b");
  scene.Commit();
  EXPECT_EQ(InputErrorMessage([&] { FindObject(scene, ""); }),
            "the scene has 2 meshes; name the object (objects: 0 'a', 1 'b')");
}

TEST(SceneObjectsTest, ObjectMeshRefusesOtherKinds) {
  const Scene scene = BallOnSphere();
  EXPECT_EQ(ObjectMesh(scene, 1, "").triangles.size(), scene.meshes()[0].triangles.size());
  EXPECT_EQ(
      InputErrorMessage([&] { ObjectMesh(scene, 0, "an OCCM is built around a mesh object"); }),
      "object 0 ('floor') is not a mesh; an OCCM is built around a mesh object");
  EXPECT_EQ(InputErrorMessage([&] { ObjectMesh(scene, 2, ""); }),
            "object 2 is not in the scene (2 objects)");
}

TEST(SceneObjectsTest, IsolatedObjectKeepsTheLightsAndSeesNoFloor) {
  const Scene scene = BallOnSphere();
  Material red;
  red.diffuse = Texture::Constant(Vec3(1, 0, 0));
  const Scene isolated = IsolateMeshObject(scene, 1, "", &red);
  ASSERT_EQ(isolated.objects().size(), 1u);
  EXPECT_EQ(isolated.objects()[0].name, "ball");
  EXPECT_EQ(isolated.lights().size(), 1u);
  EXPECT_EQ(isolated.ambient(), scene.ambient());
  // Straight down through the ball's centre: the ball, then nothing (the floor is gone).
  const Ray down(Vec3(0, 0, 3), Vec3(0, 0, -1));
  EXPECT_EQ(scene.Intersect(Ray(Vec3(0, 0, -1.5), Vec3(0, 0, -1))).object_id, 0);
  EXPECT_EQ(isolated.Intersect(Ray(Vec3(0, 0, -1.5), Vec3(0, 0, -1))).object_id, -1);
  EXPECT_EQ(isolated.Intersect(down).object_id, 0);
}

TEST(SceneObjectsTest, BoundaryEdgesCountOpenEdgesAfterMergingSeams) {
  // A closed tessellated sphere: its seam and poles repeat vertices at the same positions (up to
  // rounding), which are merged.
  EXPECT_EQ(CountBoundaryEdges(MakeDisplacedSphere(Vec3::Zero(), 1.0, 8, 16, 0)), 0);
  // A unit square of two triangles whose shared edge's vertices are stored twice: 4 open edges.
  TriangleMesh square;
  square.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0),
                     Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  square.triangles = {Eigen::Vector3i(0, 1, 2), Eigen::Vector3i(3, 4, 5)};
  EXPECT_EQ(CountBoundaryEdges(square), 4);
  // One triangle: 3.
  square.triangles.pop_back();
  EXPECT_EQ(CountBoundaryEdges(square), 3);
}

}  // namespace
}  // namespace rayset::scene

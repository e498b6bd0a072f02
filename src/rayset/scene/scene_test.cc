#include "rayset/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::scene {
namespace {

Material Diffuse(double albedo) {
  Material material;
  material.diffuse = Texture::Constant(Vec3::Constant(albedo));
  return material;
}

Rectangle Floor(double half_size_m) {
  Rectangle floor;
  floor.corner = Vec3(-half_size_m, -half_size_m, 0);
  floor.edge_u = Vec3(2 * half_size_m, 0, 0);
  floor.edge_v = Vec3(0, 2 * half_size_m, 0);
  return floor;
}

TEST(SceneTest, SphereDepthMatchesTheClosedForm) {
  Scene scene;
  const Sphere sphere{Vec3(0.3, 5.0, 0.2), 1.0};
  scene.AddSphere(sphere, Diffuse(0.5), "sphere");
  scene.Commit();
  const Vec3 origin(0.05, -0.1, 0.02);
  for (const Vec3& toward : {Vec3(0.3, 5, 0.2), Vec3(0.9, 5, 0.1), Vec3(-0.4, 4.8, 0.7)}) {
    const Ray ray(origin, toward - origin);
    // |o + t d − c| = R: t = b − √(b² − |c − o|² + R²), b = d · (c − o).
    const Vec3 to_center = sphere.center - origin;
    const double b = ray.direction.dot(to_center);
    const double expected = b - std::sqrt(b * b - to_center.squaredNorm() + 1.0);
    const SurfaceHit hit = scene.Intersect(ray);
    ASSERT_EQ(hit.object_id, 0);
    EXPECT_NEAR(hit.distance, expected, 1e-4 * expected);
    EXPECT_NEAR(hit.distance, expected, 1e-12 * expected) << "double-precision refinement";
    EXPECT_TRUE(hit.normal.isApprox((hit.point - sphere.center).normalized(), 1e-9));
  }
}

TEST(SceneTest, MissGivesNoObjectAndInfiniteDepth) {
  Scene scene;
  scene.AddSphere({Vec3(0, 5, 0), 1.0}, Diffuse(0.5), "sphere");
  scene.Commit();
  const RaySample sample = scene.Trace(Ray(Vec3::Zero(), Vec3::UnitX()), {});
  EXPECT_EQ(sample.object_id, -1);
  EXPECT_TRUE(std::isinf(sample.depth_m));
  EXPECT_EQ(sample.color, Vec3::Zero());
}

TEST(SceneTest, LambertianPlaneUnderDirectionalLightIsAlbedoTimesCosOverPi) {
  Scene scene;
  scene.AddRectangle(Floor(10), Diffuse(0.6), "floor");
  const double light_angle = 40 * std::numbers::pi / 180;
  const double irradiance = 2.0;
  scene.AddLight(Light::Directional(-Vec3(std::sin(light_angle), 0, std::cos(light_angle)),
                                    Vec3::Constant(irradiance)));
  scene.Commit();
  // The same radiance from every viewing direction (Lambertian).
  for (const Vec3& from : {Vec3(0, 0, 3), Vec3(2, -1, 1), Vec3(-3, 2, 0.5)}) {
    const Ray ray(from, Vec3(0.2, 0.1, 0) - from);
    const RaySample sample = scene.Trace(ray, {});
    ASSERT_EQ(sample.object_id, 0);
    const double expected = 0.6 * irradiance * std::cos(light_angle) / std::numbers::pi;
    EXPECT_NEAR(sample.color.x(), expected, 1e-9);
    EXPECT_TRUE(sample.normal.isApprox(Vec3::UnitZ()));
  }
}

TEST(SceneTest, PointLightFallsOffWithTheSquareOfDistance) {
  Scene scene;
  scene.AddRectangle(Floor(10), Diffuse(1.0), "floor");
  scene.AddLight(Light::Point(Vec3(0, 0, 2), Vec3::Constant(8.0)));
  scene.Commit();
  const Vec3 target(1.5, 0, 0);
  const RaySample sample = scene.Trace(Ray(Vec3(0, -1, 1), target - Vec3(0, -1, 1)), {});
  const double distance2 = 1.5 * 1.5 + 4, cos_theta = 2 / std::sqrt(distance2);
  EXPECT_NEAR(sample.color.x(), 8.0 / distance2 * cos_theta / std::numbers::pi, 1e-9);
}

TEST(SceneTest, HardShadowsBlockTheLight) {
  Scene scene;
  scene.AddRectangle(Floor(10), Diffuse(0.5), "floor");
  scene.AddSphere({Vec3(0, 0, 1), 0.3}, Diffuse(0.5), "blocker");
  scene.AddLight(Light::Directional(-Vec3::UnitZ(), Vec3::Ones()));
  scene.SetAmbient(Vec3::Constant(0.1));
  scene.Commit();
  const Ray shadowed(Vec3(0, -2, 2), Vec3(0, 0, 0) - Vec3(0, -2, 2));
  const Ray lit(Vec3(0, -2, 2), Vec3(1, 0, 0) - Vec3(0, -2, 2));
  ShadingOptions with_shadows;
  ShadingOptions without_shadows;
  without_shadows.shadows = false;
  const double ambient_only = 0.5 * 0.1;
  const double lit_value = ambient_only + 0.5 / std::numbers::pi;
  EXPECT_NEAR(scene.Trace(shadowed, with_shadows).color.x(), ambient_only, 1e-9);
  EXPECT_NEAR(scene.Trace(shadowed, without_shadows).color.x(), lit_value, 1e-9);
  EXPECT_NEAR(scene.Trace(lit, with_shadows).color.x(), lit_value, 1e-9);
  EXPECT_TRUE(scene.Occluded(Vec3(0, 0, 0.01), Vec3::UnitZ(), 5));
  EXPECT_FALSE(scene.Occluded(Vec3(0, 0, 0.01), Vec3::UnitZ(), 0.5));
}

TEST(SceneTest, NearerObjectsOccludeFartherOnesAndIdsFollowInsertion) {
  Scene scene;
  Box box;
  box.center = Vec3(0, 3, 0);
  box.half_size_m = Vec3(0.5, 0.5, 0.5);
  const int far_id = scene.AddSphere({Vec3(0, 6, 0), 1.0}, Diffuse(0.5), "far");
  const int box_id = scene.AddBox(box, Diffuse(0.5), "box");
  scene.Commit();
  EXPECT_EQ(scene.objects()[box_id].name, "box");
  const SurfaceHit front = scene.Intersect(Ray(Vec3::Zero(), Vec3::UnitY()));
  EXPECT_EQ(front.object_id, box_id);
  EXPECT_NEAR(front.distance, 2.5, 1e-12);
  EXPECT_TRUE(front.normal.isApprox(-Vec3::UnitY()));
  const SurfaceHit beside = scene.Intersect(Ray(Vec3(0.8, 0, 0), Vec3::UnitY()));
  EXPECT_EQ(beside.object_id, far_id);
  EXPECT_NEAR(beside.distance, 6 - std::sqrt(1 - 0.64), 1e-12);
}

TEST(SceneTest, RotatedBoxFacesAreExact) {
  Scene scene;
  Box box;
  box.center = Vec3(0, 4, 0);
  box.world_from_box = Eigen::AngleAxisd(std::numbers::pi / 4, Vec3::UnitZ()).toRotationMatrix();
  scene.AddBox(box, Diffuse(0.5), "box");
  scene.Commit();
  // A 45° turn about z puts an edge towards the viewer: the nearest point is 0.5·√2 closer.
  const SurfaceHit hit = scene.Intersect(Ray(Vec3(0.01, 0, 0), Vec3::UnitY()));
  EXPECT_NEAR(hit.distance, 4 - 0.5 * std::sqrt(2.0) + 0.01, 1e-12);
}

TEST(SceneTest, MeshHitsAreExactAndSmoothlyShaded) {
  TriangleMesh mesh;
  mesh.vertices = {Vec3(-1, -1, 1), Vec3(1, -1, 1), Vec3(1, 1, 1), Vec3(-1, 1, 1)};
  mesh.triangles = {Eigen::Vector3i(0, 1, 2), Eigen::Vector3i(0, 2, 3)};
  mesh.normals = {Vec3(-1, 0, 1).normalized(), Vec3(1, 0, 1).normalized(),
                  Vec3(1, 0, 1).normalized(), Vec3(-1, 0, 1).normalized()};
  Scene scene;
  scene.AddMesh(mesh, Diffuse(0.5), "quad");
  scene.Commit();
  const SurfaceHit hit = scene.Intersect(Ray(Vec3(0, 0.3, 5), -Vec3::UnitZ()));
  EXPECT_NEAR(hit.distance, 4, 1e-12);
  EXPECT_TRUE(hit.geometric_normal.isApprox(Vec3::UnitZ()));
  EXPECT_TRUE(hit.normal.isApprox(Vec3::UnitZ(), 1e-9)) << "halfway between the normals";
  const SurfaceHit left = scene.Intersect(Ray(Vec3(-0.5, 0.3, 5), -Vec3::UnitZ()));
  EXPECT_LT(left.normal.x(), -0.1);
}

TEST(SceneTest, MeshHitsNameTheTriangleHit) {
  // A ray from outside through a triangle's centroid meets that triangle first (a convex mesh).
  const TriangleMesh mesh = MakeDisplacedSphere(Vec3(0.2, -0.1, 0.3), 1.0, 8, 12, 0);
  Scene scene;
  scene.AddMesh(mesh, Diffuse(0.5), "ball");
  scene.Commit();
  for (int t = 0; t < int(mesh.triangles.size()); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const Vec3 centroid =
        (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3;
    const Vec3 outward = (centroid - Vec3(0.2, -0.1, 0.3)).normalized();
    const SurfaceHit hit = scene.Intersect(Ray(centroid + 3 * outward, -outward));
    ASSERT_EQ(hit.object_id, 0);
    EXPECT_EQ(hit.primitive_id, t);
  }
}

TEST(SceneTest, CheckerTextureFollowsTheFloorsCells) {
  Scene scene;
  Material material;
  material.diffuse = Texture::Checker(Vec3::Zero(), Vec3::Ones(), 1.0);
  scene.AddRectangle(Floor(4), material, "floor");
  scene.SetAmbient(Vec3::Ones());
  scene.Commit();
  // The floor's corner is at (−4, −4): the cell of (0.5, 0.5) is (4, 4), even.
  const auto color_at = [&](double x, double y) {
    return scene.Trace(Ray(Vec3(x, y, 1), -Vec3::UnitZ()), {}).color.x();
  };
  EXPECT_EQ(color_at(0.5, 0.5), 0.0);
  EXPECT_EQ(color_at(1.5, 0.5), 1.0);
  EXPECT_EQ(color_at(-0.5, 0.5), 1.0);
}

TEST(SceneTest, AMovingSphereSitsAtItsKeysAndOnTheLineBetween) {
  Scene scene;
  const Vec3 rest(0, 5, 0);
  const int id = scene.AddSphere({rest, 0.5}, Diffuse(0.5), "ball");
  scene.SetMotion(
      id, Motion({{0, Vec3::Zero(), Vec3::UnitZ(), 0}, {2, Vec3(1, 0, 0.5), Vec3::UnitZ(), 0}}));
  scene.Commit();
  EXPECT_TRUE(scene.has_motion());
  EXPECT_TRUE(scene.Anchor(id).isApprox(rest));
  // Seen from the origin, the near side of the sphere is |c| − r away along the ray to c.
  for (const double t : {0.0, 2.0, 0.5, 1.3, 9.0}) {
    scene.SetTime(t);
    const Vec3 center = rest + std::clamp(t / 2, 0.0, 1.0) * Vec3(1, 0, 0.5);
    EXPECT_LT((scene.WorldFromRest(id).translation() - (center - rest)).norm(), 1e-15) << t;
    const SurfaceHit hit = scene.Intersect(Ray(Vec3::Zero(), center));
    ASSERT_EQ(hit.object_id, id) << t;
    EXPECT_NEAR(hit.distance, center.norm() - 0.5, 1e-12) << t;
    EXPECT_LT((hit.normal + center.normalized()).norm(), 1e-9) << t;
  }
  // Where the sphere was at time 0, nothing is left at time 2.
  scene.SetTime(2);
  EXPECT_EQ(scene.Intersect(Ray(Vec3::Zero(), rest)).object_id, -1);
}

TEST(SceneTest, ATurningRectangleTurnsAboutItsCentreAndCarriesItsTexture) {
  Scene scene;
  Rectangle door;
  door.corner = Vec3(-1, 5, -1);
  door.edge_u = Vec3(2, 0, 0);
  door.edge_v = Vec3(0, 0, 2);
  const int id = scene.AddRectangle(door, Diffuse(0.5), "door");
  const double angle_rad = 50 * std::numbers::pi / 180;
  scene.SetMotion(id, Motion({{0, Vec3::Zero(), Vec3::UnitZ(), 0},
                              {1, Vec3::Zero(), Vec3::UnitZ(), angle_rad}}));
  scene.Commit();
  // The ray x = 0.2 along +y meets the door turned by θ about (0, 5, 0) at y = 5 + 0.2 tan θ,
  // 0.2 / cos θ from the centre along its turned edge: texture s = 1 + 0.2 / cos θ.
  for (const double fraction : {0.0, 0.4, 1.0}) {
    scene.SetTime(fraction);
    const double theta = fraction * angle_rad;
    const SurfaceHit hit = scene.Intersect(Ray(Vec3(0.2, 0, 0), Vec3::UnitY()));
    ASSERT_EQ(hit.object_id, id);
    EXPECT_NEAR(hit.distance, 5 + 0.2 * std::tan(theta), 1e-12);
    EXPECT_NEAR(hit.texture.position.x(), 1 + 0.2 / std::cos(theta), 1e-12);
    EXPECT_NEAR(hit.texture.position.y(), 1, 1e-12);
    EXPECT_LT((hit.geometric_normal - Vec3(std::sin(theta), -std::cos(theta), 0)).norm(), 1e-12);
  }
}

TEST(SceneTest, StillObjectsLookTheSameWhenOthersMove) {
  Material checker;
  checker.diffuse = Texture::Checker(Vec3::Constant(0.1), Vec3::Constant(0.9), 0.3);
  const auto make = [&](bool moving) {
    Scene scene;
    scene.AddRectangle(Floor(4), checker, "floor");
    const int ball = scene.AddSphere({Vec3(0, 1, 0.5), 0.5}, Diffuse(0.5), "ball");
    if (moving)
      scene.SetMotion(ball, Motion({{0, Vec3::Zero(), Vec3::UnitZ(), 0},
                                    {1, Vec3(0, 0, 3), Vec3::UnitZ(), 0}}));
    scene.AddLight(Light::Directional(Vec3(0.3, 0.2, -1), Vec3::Constant(2)));
    scene.Commit();
    return scene;
  };
  const Scene still = make(false);
  Scene moving = make(true);
  for (const double x : {-2.0, -0.7, 0.1, 1.9}) {
    const Ray ray(Vec3(x, -3, 2), Vec3(0.05, 1, -0.6));
    const RaySample a = still.Trace(ray, {}), b = moving.Trace(ray, {});
    EXPECT_EQ(a.object_id, b.object_id) << x;
    EXPECT_DOUBLE_EQ(a.depth_m, b.depth_m) << x;
    EXPECT_LT((a.color - b.color).norm(), 1e-12) << x;
  }
}

TEST(SceneTest, BadUseIsReported) {
  Scene empty;
  EXPECT_THROW(empty.Commit(), InputError);
  Scene scene;
  EXPECT_THROW(scene.AddSphere({Vec3::Zero(), -1.0}, Diffuse(0.5), "bad"), InputError);
  Rectangle skew;
  skew.edge_v = Vec3(1, 1, 0);
  EXPECT_THROW(scene.AddRectangle(skew, Diffuse(0.5), "skew"), InputError);
  scene.AddSphere({Vec3::Zero(), 1.0}, Diffuse(0.5), "ok");
  scene.Commit();
  EXPECT_THROW(scene.AddSphere({Vec3::Zero(), 1.0}, Diffuse(0.5), "late"), Error);
  EXPECT_THROW(scene.SetMotion(0, Motion({{0, Vec3::Zero(), Vec3::UnitZ(), 0}})), Error);
  Scene unmade;
  EXPECT_THROW(unmade.SetTime(1), Error);
  EXPECT_THROW(unmade.SetMotion(3, Motion({{0, Vec3::Zero(), Vec3::UnitZ(), 0}})), InputError);
}

}  // namespace
}  // namespace rayset::scene

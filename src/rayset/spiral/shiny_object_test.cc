#include "rayset/spiral/shiny_object.h"

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::spiral {
namespace {

TEST(MakeMeshObjectScene, StandsTheMeshUpOneMetreTallAndMakesItGlossy) {
  // A tetrahedron 2 units tall along its y axis, off the origin.
  const std::string path = ::testing::TempDir() + "/shiny_tetrahedron.obj";
  {
    std::ofstream out(path);
    out << "v 3 1 0\nv 5 1 0\nv 4 1 2\nv 4 3 1\nf 1 2 3\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
  }
  const scene::Scene scene = MakeMeshObjectScene(path, 'y');
  const scene::Scene matte = MakeMeshObjectScene(path, 'y', MatteMaterial());
  std::remove(path.c_str());
  EXPECT_EQ(matte.objects()[0].material.specular, Vec3::Zero());
  ASSERT_EQ(scene.objects().size(), 1u);
  ASSERT_EQ(scene.meshes().size(), 1u);
  const scene::Bounds3 bounds = scene.meshes()[0].bounds();
  // y onto +z, scaled to 1 m, the base's centre at the origin.
  EXPECT_NEAR(bounds.min().z(), 0, 1e-12);
  EXPECT_NEAR(bounds.max().z(), 1, 1e-12);
  EXPECT_NEAR(bounds.center().x(), 0, 1e-12);
  EXPECT_NEAR(bounds.center().y(), 0, 1e-12);
  const scene::Material& material = scene.objects()[0].material;
  EXPECT_EQ(material.shininess, ShinyMaterial().shininess);
  EXPECT_GT(material.specular.minCoeff(), 0) << "white highlights";
  EXPECT_EQ(scene.lights().size(), 3u);
  EXPECT_GT(scene.ambient().minCoeff(), 0);
  EXPECT_THROW(MakeMeshObjectScene(path, 'y'), InputError) << "the file is gone";
}

}  // namespace
}  // namespace rayset::spiral

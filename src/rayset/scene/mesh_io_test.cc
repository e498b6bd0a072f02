#include "rayset/scene/mesh_io.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/core/test_data.h"
#include "rayset/scene/default_scene.h"
#include "rayset/scene/mesh_placement.h"
#include "rayset/scene/tube_mesh.h"

namespace rayset::scene {
namespace {

std::string TempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "rayset_scene_mesh_io_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// A unit square of two triangles at z = 0.5 with texture coordinates, as OBJ.
std::string WriteSquareObj() {
  const std::string path = TempPath("square.obj");
  std::ofstream(path) << "v 0 0 0.5\nv 1 0 0.5\nv 1 1 0.5\nv 0 1 0.5\n"
                         "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                         "f 1/1 2/2 3/3 4/4\n";
  return path;
}

TEST(MeshIoTest, ReadsATinyObjWrittenByTheTest) {
  const TriangleMesh mesh = LoadMesh(WriteSquareObj());
  EXPECT_EQ(mesh.triangles.size(), 2u);
  ASSERT_EQ(mesh.uvs.size(), mesh.vertices.size());
  ASSERT_EQ(mesh.normals.size(), mesh.vertices.size());
  for (const Vec3& n : mesh.normals) EXPECT_TRUE(n.isApprox(Vec3::UnitZ(), 1e-6));
  EXPECT_TRUE(mesh.bounds().min().isApprox(Vec3(0, 0, 0.5)));
  EXPECT_TRUE(mesh.bounds().max().isApprox(Vec3(1, 1, 0.5)));
}

TEST(MeshIoTest, ReadsTheBunnyWhenInstalled) {
  RAYSET_SKIP_WITHOUT_DATA(std::filesystem::is_regular_file(kOpenCvDocBunnyPath),
                           "opencv-doc's bunny.ply");
  const TriangleMesh mesh = LoadMesh(kOpenCvDocBunnyPath);
  EXPECT_GT(mesh.triangles.size(), 3000u);
  EXPECT_EQ(mesh.normals.size(), mesh.vertices.size());
}

TEST(MeshIoTest, MissingFileIsAnInputErrorNamingIt) {
  try {
    LoadMesh("/nonexistent/dir/model.ply");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/model.ply"), std::string::npos);
  }
}

TEST(MeshIoTest, CorruptFileIsAnInputErrorNamingIt) {
  const std::string path = TempPath("corrupt.ply");
  std::ofstream(path) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                         "end_header\n1 2\ngarbage\n";
  try {
    LoadMesh(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  const std::string points = TempPath("points.obj");
  std::ofstream(points) << "v 0 0 0\nv 1 0 0\n";
  EXPECT_THROW(LoadMesh(points), InputError);
}

TEST(MeshIoTest, WrittenObjReadsBack) {
  const TriangleMesh mesh = MakeKnotTube("trefoil");
  const std::string path = TempPath("trefoil.obj");
  WriteObjMesh(path, mesh);
  const TriangleMesh back = LoadMesh(path);
  // assimp reads single precision and may renumber vertices; the triangles keep their order.
  ASSERT_EQ(back.triangles.size(), mesh.triangles.size());
  EXPECT_EQ(back.vertices.size(), mesh.vertices.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT((back.vertices[back.triangles[t][k]] - mesh.vertices[mesh.triangles[t][k]]).norm(),
                1e-6);
      EXPECT_LT((back.normals[back.triangles[t][k]] - mesh.normals[mesh.triangles[t][k]]).norm(),
                1e-6);
    }
  }
}

TEST(MeshPlacementTest, StandsAYUpMeshOnTheGround) {
  TriangleMesh mesh = MakeDisplacedSphere(Vec3(5, 5, 5), 2, 8, 12, 0);
  // Stretch it along its own y, which becomes world z.
  mesh.Transform(Vec3(1, 3, 1).asDiagonal(), 1, Vec3::Zero());
  MeshPlacement placement;
  placement.up_axis = 'y';
  placement.height_m = 0.6;
  placement.base_center = Vec3(1, 2, 0);
  PlaceMesh(placement, &mesh);
  const Bounds3 box = mesh.bounds();
  EXPECT_NEAR(box.sizes().z(), 0.6, 1e-12);
  EXPECT_NEAR(box.min().z(), 0, 1e-12);
  EXPECT_NEAR(box.center().x(), 1, 1e-12);
  EXPECT_NEAR(box.center().y(), 2, 1e-12);
  EXPECT_NEAR(box.sizes().x(), 0.2, 1e-2) << "a third of the height across";
}

TEST(TriangleMeshTest, DisplacedSphereHasTheExpectedTriangleCount) {
  const TriangleMesh mesh = MakeDisplacedSphere(Vec3::Zero(), 1, 10, 16, 0.05);
  EXPECT_EQ(mesh.triangles.size(), std::size_t(2 * 10 * 16 - 2 * 16));
  EXPECT_NO_THROW(mesh.Check("sphere"));
  for (const Eigen::Vector3i& triangle : mesh.triangles) {
    for (const int v : triangle) {
      EXPECT_NEAR(mesh.vertices[v].norm(), 1, 0.05 * 1.75 + 1e-12);
      EXPECT_GT(mesh.normals[v].dot(mesh.vertices[v].normalized()), 0.5) << "outward normals";
    }
  }
}

}  // namespace
}  // namespace rayset::scene

#include "rayset/scene/tube_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::scene {
namespace {

// Signed volume enclosed by the triangles (divergence theorem): positive when wound outward.
double SignedVolume(const TriangleMesh& mesh) {
  double volume = 0;
  for (const Eigen::Vector3i& t : mesh.triangles)
    volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6;
  return volume;
}

double Length(const std::vector<Vec3>& curve) {
  double length = 0;
  for (std::size_t i = 0; i < curve.size(); ++i)
    length += (curve[(i + 1) % curve.size()] - curve[i]).norm();
  return length;
}

TEST(TubeMeshTest, TorusKnotLiesOnItsTorus) {
  for (const Vec3& p : TorusKnotCurve(2, 3, 300)) {
    const double ring = std::hypot(p.x(), p.y()) - 2;
    EXPECT_NEAR(ring * ring + p.z() * p.z(), 1, 1e-12);
  }
}

TEST(TubeMeshTest, TrefoilTubeIsClosedOrientedAndRound) {
  const int n = 240, sides = 12;
  const double radius = 0.35;
  const std::vector<Vec3> curve = TorusKnotCurve(2, 3, n);
  const TriangleMesh tube = MakeTube(curve, radius, sides);
  ASSERT_EQ(tube.vertices.size(), std::size_t(n * sides));
  ASSERT_EQ(tube.triangles.size(), std::size_t(2 * n * sides));
  EXPECT_NO_THROW(tube.Check("tube"));
  // Closed and consistently wound: every directed edge once, and its reverse once.
  std::map<std::pair<int, int>, int> edges;
  for (const Eigen::Vector3i& t : tube.triangles)
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, count] : edges) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(edges.count({edge.second, edge.first}), 1u);
  }
  // Every ring round its curve point, in the plane across the curve.
  for (int i = 0; i < n; ++i) {
    const Vec3 tangent = (curve[(i + 1) % n] - curve[(i + n - 1) % n]).normalized();
    for (int j = 0; j < sides; ++j) {
      const Vec3 offset = tube.vertices[i * sides + j] - curve[i];
      EXPECT_NEAR(offset.norm(), radius, 1e-12);
      EXPECT_NEAR(offset.dot(tangent), 0, 1e-12);
    }
  }
  // The volume of a tube that does not cut itself is its cross-section times its length (a
  // polygon of 12 sides holds 95.5 % of the circle's area).
  const double polygon_area =
      0.5 * sides * radius * radius * std::sin(2 * std::numbers::pi / sides);
  EXPECT_NEAR(SignedVolume(tube) / (polygon_area * Length(curve)), 1, 0.01);
}

TEST(TubeMeshTest, FramesCloseWithoutATwist) {
  // Vertex j of the last ring lies beside vertex j of the first, as along the rest of the tube.
  const int n = 200, sides = 10;
  for (const std::vector<Vec3>& curve : {TorusKnotCurve(3, 5, n), FigureEightKnotCurve(n)}) {
    const TriangleMesh tube = MakeTube(curve, 0.2, sides);
    double widest_step = 0;
    for (int i = 0; i + 1 < n; ++i)
      for (int j = 0; j < sides; ++j)
        widest_step =
            std::max(widest_step,
                     (tube.vertices[(i + 1) * sides + j] - tube.vertices[i * sides + j]).norm());
    for (int j = 0; j < sides; ++j)
      EXPECT_LT((tube.vertices[j] - tube.vertices[(n - 1) * sides + j]).norm(), 1.05 * widest_step);
  }
}

TEST(TubeMeshTest, KnotTubesKeepClearOfThemselves) {
  // No vertex lies inside another stretch of its tube: every vertex is at least the radius away
  // from every ring's centre (a point of the curve), not only its own.
  for (const std::string& name : KnotTubeNames()) {
    const TriangleMesh tube = MakeKnotTube(name);
    const int sides = 16, rings = int(tube.vertices.size()) / sides;
    std::vector<Vec3> centres(rings, Vec3::Zero());
    for (int i = 0; i < rings; ++i)
      for (int j = 0; j < sides; ++j) centres[i] += tube.vertices[i * sides + j] / sides;
    const double radius = (tube.vertices[0] - centres[0]).norm();
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vec3& v : tube.vertices)
      for (const Vec3& c : centres) nearest = std::min(nearest, (v - c).norm());
    // The rings' centres are the curve's points up to the polygon's inset (cos(π/16)).
    EXPECT_GT(nearest, 0.99 * radius) << name;
    EXPECT_GT(SignedVolume(tube), 0) << name << ": wound outward";
  }
}

TEST(TubeMeshTest, RejectsBadInput) {
  try {
    TorusKnotCurve(2, 4, 100);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("coprime"), std::string::npos) << e.what();
  }
  try {
    MakeTube(TorusKnotCurve(2, 3, 100), 0, 8);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("radius 0 m"), std::string::npos) << e.what();
  }
  try {
    MakeTube({Vec3::Zero(), Vec3::Zero(), Vec3::UnitX()}, 0.1, 8);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("repeats"), std::string::npos) << e.what();
  }
  try {
    MakeKnotTube("granny");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'granny': not one of trefoil,"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rayset::scene

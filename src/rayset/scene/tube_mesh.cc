#include "rayset/scene/tube_mesh.h"

#include <cmath>
#include <numbers>
#include <numeric>

#include <fmt/ranges.h>
#include <Eigen/Geometry>

#include "rayset/core/error.h"

namespace rayset::scene {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

struct KnotTubeSpec {
  const char* name;
  int p, q;  // a torus knot; 0, 0 for the figure-eight
  double radius;
};
constexpr KnotTubeSpec kKnotTubes[] = {{"trefoil", 2, 3, 0.4},
                                       {"cinquefoil", 2, 5, 0.3},
                                       {"torus-3-4", 3, 4, 0.35},
                                       {"torus-3-5", 3, 5, 0.3},
                                       {"figure-eight", 0, 0, 0.3}};

}  // namespace

std::vector<Vec3> TorusKnotCurve(int p, int q, int count) {
  CheckInput(p >= 1 && q >= 1 && std::gcd(p, q) == 1 && count >= 3,
             "torus knot ({}, {}) with {} points: p, q must be coprime and positive, at least 3 "
             "points",
             p, q, count);
  std::vector<Vec3> curve;
  for (int i = 0; i < count; ++i) {
    const double phi = kTwoPi * i / count;
    const double r = 2 + std::cos(q * phi);
    curve.emplace_back(r * std::cos(p * phi), r * std::sin(p * phi), -std::sin(q * phi));
  }
  return curve;
}

std::vector<Vec3> FigureEightKnotCurve(int count) {
  CheckInput(count >= 3, "figure-eight knot with {} points: at least 3", count);
  std::vector<Vec3> curve;
  for (int i = 0; i < count; ++i) {
    const double t = kTwoPi * i / count;
    const double r = 2 + std::cos(2 * t);
    curve.emplace_back(r * std::cos(3 * t), r * std::sin(3 * t), std::sin(4 * t));
  }
  return curve;
}

TriangleMesh MakeTube(const std::vector<Vec3>& centreline, double radius_m, int sides) {
  const int n = int(centreline.size());
  CheckInput(n >= 3 && sides >= 3 && std::isfinite(radius_m) && radius_m > 0,
             "tube of {} points, {} sides, radius {} m: at least 3 points and 3 sides, a positive "
             "radius",
             n, sides, radius_m);
  // Tangents by central differences.
  std::vector<Vec3> tangent(n);
  for (int i = 0; i < n; ++i) {
    const Vec3 step = centreline[(i + 1) % n] - centreline[(i + n - 1) % n];
    CheckInput(step.norm() > 0 && (centreline[(i + 1) % n] - centreline[i]).norm() > 0,
               "tube centreline: point {} repeats its neighbour", i);
    tangent[i] = step.normalized();
  }
  // Parallel transport: each frame vector turned by the least rotation taking one tangent to
  // the next.
  std::vector<Vec3> normal(n);
  const Vec3 any = std::abs(tangent[0].x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  normal[0] = (any - any.dot(tangent[0]) * tangent[0]).normalized();
  const auto transport = [&](const Vec3& v, int from, int to) {
    // Rodrigues' rotation about tangent[from] × tangent[to].
    const Vec3 axis = tangent[from].cross(tangent[to]);
    const double sine = axis.norm(), cosine = tangent[from].dot(tangent[to]);
    Vec3 w = v;
    if (sine > 1e-12) {
      const Vec3 k = axis / sine;
      w = cosine * v + sine * k.cross(v) + (1 - cosine) * k.dot(v) * k;
    }
    return Vec3((w - w.dot(tangent[to]) * tangent[to]).normalized());
  };
  for (int i = 1; i < n; ++i) normal[i] = transport(normal[i - 1], i - 1, i);
  // The closing twist: the angle about tangent[0] from the frame carried all the way round back
  // to the first one, undone a share per ring.
  const Vec3 back = transport(normal[n - 1], n - 1, 0);
  const double twist = std::atan2(tangent[0].dot(back.cross(normal[0])), back.dot(normal[0]));
  TriangleMesh mesh;
  for (int i = 0; i < n; ++i) {
    const Vec3 u = Eigen::AngleAxisd(twist * i / n, tangent[i]) * normal[i];
    const Vec3 v = tangent[i].cross(u);
    for (int j = 0; j < sides; ++j) {
      const double angle = kTwoPi * j / sides;
      mesh.vertices.push_back(centreline[i] +
                              radius_m * (std::cos(angle) * u + std::sin(angle) * v));
    }
  }
  // Ring i's vertex j to ring i + 1: (u, v, t) is right-handed, so going round j anticlockwise
  // about t and forward along t winds the quads outward as (a, b, c), (a, c, d).
  const auto index = [&](int i, int j) { return (i % n) * sides + j % sides; };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < sides; ++j) {
      const int a = index(i, j), b = index(i, j + 1), c = index(i + 1, j + 1), d = index(i + 1, j);
      mesh.triangles.emplace_back(a, b, c);
      mesh.triangles.emplace_back(a, c, d);
    }
  }
  mesh.ComputeVertexNormals();
  return mesh;
}

TriangleMesh MakeKnotTube(const std::string& name) {
  constexpr int kPoints = 480, kSides = 16;
  for (const KnotTubeSpec& spec : kKnotTubes) {
    if (name != spec.name) continue;
    return MakeTube(
        spec.p > 0 ? TorusKnotCurve(spec.p, spec.q, kPoints) : FigureEightKnotCurve(kPoints),
        spec.radius, kSides);
  }
  throw InputError(
      fmt::format("knot tube '{}': not one of {}", name, fmt::join(KnotTubeNames(), ", ")));
}

std::vector<std::string> KnotTubeNames() {
  std::vector<std::string> names;
  for (const KnotTubeSpec& spec : kKnotTubes) names.push_back(spec.name);
  return names;
}

}  // namespace rayset::scene

#include "rayset/scene/triangle_mesh.h"

#include <cmath>
#include <numbers>
#include <string>

#include "rayset/core/error.h"

namespace rayset::scene {

void TriangleMesh::Check(const std::string& what) const {
  CheckInput(!triangles.empty(), "{}: mesh has no triangles", what);
  for (const Vec3& v : vertices)
    CheckInput(v.allFinite(), "{}: mesh has a non-finite vertex", what);
  const int count = int(vertices.size());
  for (const Eigen::Vector3i& t : triangles)
    CheckInput(t.minCoeff() >= 0 && t.maxCoeff() < count,
               "{}: triangle index {} is out of range (the mesh has {} vertices)", what,
               t.maxCoeff(), count);
  CheckInput(normals.empty() || normals.size() == vertices.size(), "{}: {} normals for {} vertices",
             what, normals.size(), vertices.size());
  CheckInput(uvs.empty() || uvs.size() == vertices.size(),
             "{}: {} texture coordinates for {} vertices", what, uvs.size(), vertices.size());
}

Bounds3 TriangleMesh::bounds() const {
  Bounds3 box;
  for (const Vec3& v : vertices) box.extend(v);
  return box;
}

void TriangleMesh::Transform(const Mat3& rotation, double scale, const Vec3& translation) {
  for (Vec3& v : vertices) v = scale * (rotation * v) + translation;
  for (Vec3& n : normals) n = rotation * n;
}

void TriangleMesh::ComputeVertexNormals() {
  normals.assign(vertices.size(), Vec3::Zero());
  for (const Eigen::Vector3i& t : triangles) {
    // The cross product's length is twice the area: an area-weighted sum.
    const Vec3 face = (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
    for (int k = 0; k < 3; ++k) normals[t[k]] += face;
  }
  for (Vec3& n : normals) {
    const double length = n.norm();
    n = length > 0 ? Vec3(n / length) : Vec3::UnitZ();
  }
}

TriangleMesh MakeDisplacedSphere(const Vec3& center, double radius_m, int rings, int segments,
                                 double amplitude) {
  CheckInput(rings >= 2 && segments >= 3, "sphere tessellation {}x{} is too coarse", rings,
             segments);
  TriangleMesh mesh;
  mesh.vertices.reserve(std::size_t(rings + 1) * (segments + 1));
  for (int i = 0; i <= rings; ++i) {
    const double polar = std::numbers::pi * i / rings;
    for (int j = 0; j <= segments; ++j) {
      const double azimuth = 2 * std::numbers::pi * j / segments;
      const Vec3 direction(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
                           std::cos(polar));
      const double bump = std::sin(5 * polar) * std::cos(4 * azimuth) +
                          0.5 * std::sin(11 * polar + 1) * std::sin(9 * azimuth) +
                          0.25 * std::cos(23 * polar) * std::cos(17 * azimuth + 2);
      mesh.vertices.push_back(center + radius_m * (1 + amplitude * bump) * direction);
      mesh.uvs.emplace_back(double(j) / segments, 1 - double(i) / rings);
    }
  }
  const auto index = [segments](int i, int j) { return i * (segments + 1) + j; };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const int a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1), d = index(i, j + 1);
      if (i != 0) mesh.triangles.emplace_back(a, b, d);
      if (i != rings - 1) mesh.triangles.emplace_back(d, b, c);
    }
  }
  mesh.ComputeVertexNormals();
  return mesh;
}

}  // namespace rayset::scene

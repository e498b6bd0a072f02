#include "rayset/spiral/spiral_build.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/parallel.h"
#include "rayset/core/progress.h"
#include "rayset/raysets/spiral_texture.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/mesh_io.h"
#include "rayset/scene/mesh_placement.h"

namespace rayset::spiral {
namespace {

using scene::Bounds3;
using scene::TriangleMesh;

// Finds the triangle of a mesh through a point (a uniform grid over the triangles' boxes) and
// returns its winding normal: the scene reports normals turned towards the ray, so the
// front-facing test of 4.2.4 needs the mesh's own orientation.
class WindingLookup {
 public:
  explicit WindingLookup(const TriangleMesh& mesh) : mesh_(&mesh), bounds_(mesh.bounds()) {
    const int side = std::clamp(int(std::cbrt(double(mesh.triangles.size()))) * 2, 1, 128);
    const Vec3 size = bounds_.sizes().cwiseMax(1e-9);
    cell_m_ = size / side;
    dims_ = Eigen::Vector3i::Constant(side);
    cells_.resize(std::size_t(side) * side * side);
    for (int t = 0; t < int(mesh.triangles.size()); ++t) {
      Bounds3 box;
      for (int c = 0; c < 3; ++c) box.extend(mesh.vertices[mesh.triangles[t][c]]);
      const Eigen::Vector3i lo = Cell(box.min()), hi = Cell(box.max());
      for (int z = lo.z(); z <= hi.z(); ++z)
        for (int y = lo.y(); y <= hi.y(); ++y)
          for (int x = lo.x(); x <= hi.x(); ++x) cells_[Index(x, y, z)].push_back(t);
    }
    tolerance_m_ = 1e-6 * std::max(1.0, bounds_.diagonal().norm());
  }

  // The unit winding normal (v1 − v0) × (v2 − v0) of the triangle through `point`; zero when
  // no triangle passes within the tolerance.
  Vec3 NormalAt(const Vec3& point) const {
    const Eigen::Vector3i c = Cell(point);
    double best = tolerance_m_ * 10;
    Vec3 normal = Vec3::Zero();
    for (int t : cells_[Index(c.x(), c.y(), c.z())]) {
      const Eigen::Vector3i& tri = mesh_->triangles[t];
      const Vec3 &a = mesh_->vertices[tri[0]], &b = mesh_->vertices[tri[1]],
                 &d = mesh_->vertices[tri[2]];
      const Vec3 n = (b - a).cross(d - a);
      const double area2 = n.squaredNorm();
      if (area2 == 0) continue;
      const double distance = std::abs(n.dot(point - a)) / std::sqrt(area2);
      if (distance >= best) continue;
      // Barycentric coordinates of the point's projection.
      const double w1 = (point - a).cross(d - a).dot(n) / area2;
      const double w2 = (b - a).cross(point - a).dot(n) / area2;
      const double slack = 1e-6;
      if (w1 < -slack || w2 < -slack || w1 + w2 > 1 + slack) continue;
      best = distance;
      normal = n.normalized();
    }
    return normal;
  }

 private:
  Eigen::Vector3i Cell(const Vec3& p) const {
    Eigen::Vector3i c;
    for (int i = 0; i < 3; ++i)
      c[i] = std::clamp(int((p[i] - bounds_.min()[i]) / cell_m_[i]), 0, dims_[i] - 1);
    return c;
  }
  std::size_t Index(int x, int y, int z) const {
    return (std::size_t(z) * dims_.y() + y) * dims_.x() + x;
  }

  const TriangleMesh* mesh_;
  Bounds3 bounds_;
  Vec3 cell_m_;
  Eigen::Vector3i dims_;
  std::vector<std::vector<int>> cells_;
  double tolerance_m_ = 0;
};

// One front-facing intersection of a layered-depth-image ray.
struct Layer {
  double depth_m = 0;
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::Zero();  // towards the rectangle
};

class Builder {
 public:
  Builder(const scene::Scene& scene, const std::vector<SupportRect>& rects,
          const std::vector<Photo>& photos, const BuildOptions& options)
      : scene_(scene), rects_(rects), photos_(photos), options_(options) {
    const Bounds3 bounds = scene.bounds();
    scale_m_ = std::max(1e-6, bounds.diagonal().norm());
    epsilon_m_ = 1e-5 * scale_m_;
    for (const scene::Scene::Object& object : scene.objects()) {
      lookups_.emplace_back();
      if (object.kind == scene::Scene::ObjectKind::kMesh)
        lookups_.back() = std::make_unique<WindingLookup>(scene.meshes()[object.index]);
    }
  }

  SpiralObject Build() {
    SpiralObject object;
    for (const SupportRect& rect : rects_) {
      object.textures.push_back(
          {raysets::SpiralTexture(rect.rectangle, rect.width_px, rect.height_px, options_.k),
           {},
           {},
           {}});
    }
    OrientMeshes(object);
    std::array<double, 3> sum = {0, 0, 0};
    std::int64_t layers = 0;
    for (std::size_t t = 0; t < object.textures.size(); ++t) {
      SpiralTextureData& texture = object.textures[t];
      BuildLayeredDepthImage(rects_[t].centre_of_projection, &texture);
      for (int l = 0; l < texture.ldi.num_layers(); ++l)
        for (int c = 0; c < 3; ++c) sum[c] += texture.ldi.rgb[3 * l + c];
      layers += texture.ldi.num_layers();
    }
    CheckInput(layers > 0, "no ray of any support rectangle hits the object");
    for (int c = 0; c < 3; ++c) {
      object.zero_rgb[c] =
          std::uint8_t(options_.zero_level >= 0 ? options_.zero_level
                                                : std::lround(0.5 * sum[c] / double(layers)));
    }
    for (SpiralTextureData& texture : object.textures) {
      BuildViewDependentImages(object, &texture);
      texture.code = EncodeRaw(texture.vd);
    }
    return object;
  }

 private:
  // The winding normal at a hit, oriented; zero for analytic objects.
  Vec3 WindingNormal(const scene::SurfaceHit& hit) const {
    const std::unique_ptr<WindingLookup>& lookup = lookups_[hit.object_id];
    return lookup ? Vec3(orientation_ * lookup->NormalAt(hit.point)) : Vec3::Zero();
  }

  // Meshes from scans are wound either way: orient them so that most first hits of the
  // rectangles' rays face the rectangle, as the outside of a closed object does.
  void OrientMeshes(const SpiralObject& object) {
    std::int64_t facing = 0, away = 0;
    for (const SpiralTextureData& texture : object.textures) {
      const raysets::ParametricPlane& rect = texture.geometry.rectangle();
      const Vec3 inward = -texture.geometry.world_from_local().col(2);
      for (int j = 0; j < 16; ++j) {
        for (int i = 0; i < 16; ++i) {
          const scene::SurfaceHit hit =
              scene_.Intersect(Ray(rect.At((i + 0.5) / 16, (j + 0.5) / 16), inward));
          if (hit.object_id < 0) continue;
          const Vec3 n = WindingNormal(hit);
          facing += n.dot(inward) < 0;
          away += n.dot(inward) > 0;
        }
      }
    }
    if (away > facing) orientation_ = -1;
  }

  // Whether `point` (outward normal `normal`) is seen by `photo`, and its colour there.
  bool ColourInPhoto(const Vec3& point, const Vec3& normal, const Photo& photo,
                     std::array<float, 3>* rgb) const {
    Vec2 pixel;
    if (!photo.camera.Project(point, &pixel)) return false;
    if (pixel.x() < 0 || pixel.y() < 0 || pixel.x() >= photo.rgb.width() ||
        pixel.y() >= photo.rgb.height())
      return false;
    const Vec3 to_camera = photo.camera.center() - point;
    if (to_camera.dot(normal) <= 0) return false;
    const double distance = to_camera.norm();
    // Visibility by ray casting towards the photo's centre.
    if (scene_.Occluded(point + epsilon_m_ * normal, to_camera / distance, distance - epsilon_m_))
      return false;
    photo.rgb.SampleBilinear(pixel.x(), pixel.y(), rgb->data());
    return true;
  }

  // The diffuse colour of a point: the per-channel median over the photos where it is visible.
  bool MedianColour(const Vec3& point, const Vec3& normal, std::array<std::uint8_t, 3>* rgb) const {
    std::array<std::vector<float>, 3> samples;
    for (const Photo& photo : photos_) {
      std::array<float, 3> colour;
      if (!ColourInPhoto(point, normal, photo, &colour)) continue;
      for (int c = 0; c < 3; ++c) samples[c].push_back(colour[c]);
    }
    if (samples[0].empty()) return false;
    for (int c = 0; c < 3; ++c) {
      std::vector<float>& s = samples[c];
      std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
      (*rgb)[c] = std::uint8_t(std::clamp(std::lround(s[s.size() / 2]), 0L, 255L));
    }
    return true;
  }

  void BuildLayeredDepthImage(const std::optional<Vec3>& centre, SpiralTextureData* texture) const {
    const raysets::SpiralTexture& geometry = texture->geometry;
    const raysets::ParametricPlane& rect = geometry.rectangle();
    const Mat3& frame = geometry.world_from_local();
    const Vec3 inward = -frame.col(2);
    const int width = geometry.width_px(), height = geometry.height_px();
    // Depth range: the deepest vertex behind the rectangle.
    double max_depth = 0;
    for (const TriangleMesh& mesh : scene_.meshes())
      for (const Vec3& v : mesh.vertices)
        max_depth = std::max(max_depth, inward.dot(v - rect.origin));
    if (scene_.meshes().empty()) {
      for (int corner = 0; corner < 8; ++corner) {
        const Vec3 c = scene_.bounds().corner(Bounds3::CornerType(corner));
        max_depth = std::max(max_depth, inward.dot(c - rect.origin));
      }
    }
    LayeredDepthImage& ldi = texture->ldi;
    ldi.width = width;
    ldi.height = height;
    ldi.max_depth_m = max_depth * 1.001 + epsilon_m_;
    if (centre) ldi.centre_local = frame.transpose() * (*centre - rect.origin);
    std::vector<std::vector<std::uint8_t>> codes(std::size_t(width) * height);
    std::vector<std::vector<std::uint8_t>> colours(codes.size());
    Progress progress("spiral: layered depth image", height);
    ParallelFor(0, height, [&](std::int64_t j) {
      for (int i = 0; i < width; ++i) {
        std::vector<Layer> layers;
        const Vec3 start = rect.At((i + 0.5) / width, (j + 0.5) / height);
        // The pixel's ray: along −normal, or from the centre of projection through the pixel.
        const Vec3 direction = centre ? Vec3((start - *centre).normalized()) : inward;
        const double depth_per_m = direction.dot(inward);
        Vec3 origin = start;
        int hits = 0;
        while (int(layers.size()) < options_.max_layers && hits < 64) {
          const double depth = inward.dot(origin - rect.origin);
          const scene::SurfaceHit hit =
              scene_.Intersect(Ray(origin, direction), (ldi.max_depth_m - depth) / depth_per_m);
          if (hit.object_id < 0) break;
          ++hits;
          // Only surfaces facing the image plane (4.2.4); analytic solids by parity.
          const Vec3 winding = WindingNormal(hit);
          const bool front = winding.isZero() ? hits % 2 == 1 : winding.dot(direction) < 0;
          if (front) layers.push_back({inward.dot(hit.point - rect.origin), hit.point, hit.normal});
          origin = hit.point + epsilon_m_ * direction;
        }
        const std::size_t p = std::size_t(j) * width + i;
        for (const Layer& layer : layers) {
          std::array<std::uint8_t, 3> rgb = {0, 0, 0};
          if (!MedianColour(layer.point, layer.normal, &rgb)) continue;
          codes[p].push_back(ldi.Quantise(layer.depth_m));
          colours[p].insert(colours[p].end(), rgb.begin(), rgb.end());
        }
      }
      progress.Advance();
    });
    ldi.offsets.assign(codes.size() + 1, 0);
    for (std::size_t p = 0; p < codes.size(); ++p) {
      ldi.offsets[p + 1] = ldi.offsets[p] + std::uint32_t(codes[p].size());
      ldi.depth_code.insert(ldi.depth_code.end(), codes[p].begin(), codes[p].end());
      ldi.rgb.insert(ldi.rgb.end(), colours[p].begin(), colours[p].end());
    }
  }

  // The diffuse colour of a surface point from the layered depth image of the texture whose
  // normal is closest to the surface normal (4.2.4): the layer nearest in depth, in the pixel or
  // its 8 neighbours.
  bool DiffuseFromLayers(const SpiralObject& object, const Vec3& point, const Vec3& normal,
                         std::array<int, 3>* rgb) const {
    int best_texture = 0;
    double best_alignment = -2;
    for (int t = 0; t < int(object.textures.size()); ++t) {
      const double alignment = normal.dot(object.textures[t].geometry.world_from_local().col(2));
      if (alignment > best_alignment) {
        best_alignment = alignment;
        best_texture = t;
      }
    }
    const SpiralTextureData& texture = object.textures[best_texture];
    const LayeredDepthImage& ldi = texture.ldi;
    const raysets::ParametricPlane& rect = texture.geometry.rectangle();
    const Vec3 local = texture.geometry.world_from_local().transpose() * (point - rect.origin);
    const double pitch_x = rect.a_axis.norm() / ldi.width,
                 pitch_y = rect.b_axis.norm() / ldi.height;
    const Vec2 on_rect = ldi.ImagePoint(local);
    const int px = int(std::floor(on_rect.x() / pitch_x)),
              py = int(std::floor(on_rect.y() / pitch_y));
    const double depth = -local.z();
    double best = std::numeric_limits<double>::infinity();
    for (int ring = 0; ring <= 1 && !std::isfinite(best); ++ring) {
      for (int dy = -ring; dy <= ring; ++dy) {
        for (int dx = -ring; dx <= ring; ++dx) {
          const int x = px + dx, y = py + dy;
          if (x < 0 || y < 0 || x >= ldi.width || y >= ldi.height) continue;
          const std::size_t p = std::size_t(y) * ldi.width + x;
          for (std::uint32_t l = ldi.offsets[p]; l < ldi.offsets[p + 1]; ++l) {
            const double error = std::abs(ldi.Depth(int(l)) - depth);
            if (error >= best) continue;
            best = error;
            for (int c = 0; c < 3; ++c) (*rgb)[c] = ldi.rgb[3 * l + c];
          }
        }
      }
    }
    return std::isfinite(best);
  }

  // The colour of S seen along `to_viewer` (4.2.4): of the photos where S is visible, the four
  // with the highest d · (T_i − S) / |T_i − S|; the first three weighted by their excess over the
  // fourth.
  bool ViewColour(const Vec3& point, const Vec3& normal, const Vec3& to_viewer,
                  std::array<float, 3>* rgb) const {
    std::vector<std::pair<double, int>> order;
    order.reserve(photos_.size());
    for (int i = 0; i < int(photos_.size()); ++i) {
      order.push_back({to_viewer.dot((photos_[i].camera.center() - point).normalized()), i});
    }
    std::sort(order.begin(), order.end(), std::greater<>());
    std::array<std::array<float, 3>, 4> colours;
    std::array<double, 4> scores;
    int found = 0;
    for (const auto& [score, i] : order) {
      if (found == 4) break;
      if (!ColourInPhoto(point, normal, photos_[i], &colours[found])) continue;
      scores[found++] = score;
    }
    if (found == 0) return false;
    double total = 0;
    std::array<double, 3> weights = {0, 0, 0};
    const int used = std::min(found, 3);
    for (int i = 0; i < used; ++i) {
      weights[i] = found == 4 ? scores[i] - scores[3] : 1.0;
      total += weights[i];
    }
    if (total <= 0) {
      weights = {1, 1, 1};
      total = used;
    }
    *rgb = {0, 0, 0};
    for (int i = 0; i < used; ++i)
      for (int c = 0; c < 3; ++c) (*rgb)[c] += float(weights[i] / total) * colours[i][c];
    return true;
  }

  void BuildViewDependentImages(const SpiralObject& object, SpiralTextureData* texture) const {
    const raysets::SpiralTexture& geometry = texture->geometry;
    const raysets::SpiralDirections& spiral = geometry.directions();
    const raysets::ParametricPlane& rect = geometry.rectangle();
    const int n = spiral.count();
    texture->vd.clear();
    std::vector<std::pair<int, int>> rows;
    for (int q = 0; q < n; ++q) {
      texture->vd.emplace_back(geometry.ImageWidth(q), geometry.ImageHeight(q), 3);
      texture->vd.back().Fill(0);
      for (int y = 0; y < geometry.ImageHeight(q); ++y) rows.push_back({q, y});
    }
    Progress progress("spiral: view-dependent images", std::int64_t(rows.size()));
    ParallelFor(0, std::int64_t(rows.size()), [&](std::int64_t r) {
      const auto [q, v] = rows[r];
      const Vec3 to_viewer = geometry.world_from_local() * spiral.direction(q);
      const raysets::AdaptiveScale scale = raysets::AdaptiveScaleFor(spiral.direction(q));
      ImageU8& image = texture->vd[q];
      for (int u = 0; u < image.width(); ++u) {
        std::uint8_t* out = image.pixel(u, v);
        for (int c = 0; c < 3; ++c) out[c] = object.zero_rgb[c];
        // Eq. 4-10: the pixel's ray leaves the rectangle at (u / R_x, v / R_y).
        const Vec3 origin = rect.At((u + 0.5) / scale.x / geometry.width_px(),
                                    (v + 0.5) / scale.y / geometry.height_px());
        const scene::SurfaceHit hit = scene_.Intersect(Ray(origin, -to_viewer));
        if (hit.object_id < 0) continue;
        std::array<float, 3> seen;
        std::array<int, 3> diffuse;
        if (!ViewColour(hit.point, hit.normal, to_viewer, &seen)) continue;
        if (!DiffuseFromLayers(object, hit.point, hit.normal, &diffuse)) continue;
        for (int c = 0; c < 3; ++c) {
          out[c] = std::uint8_t(
              std::clamp(std::lround(seen[c] - diffuse[c] + object.zero_rgb[c]), 0L, 255L));
        }
      }
      progress.Advance();
    });
  }

  const scene::Scene& scene_;
  const std::vector<SupportRect>& rects_;
  const std::vector<Photo>& photos_;
  BuildOptions options_;
  std::vector<std::unique_ptr<WindingLookup>> lookups_;
  double orientation_ = 1;
  double scale_m_ = 1;
  double epsilon_m_ = 1e-6;
};

Vec3 ReadCorner(const nlohmann::json& node, const std::string& where) {
  CheckInput(node.is_array() && node.size() == 3 && node[0].is_number() && node[1].is_number() &&
                 node[2].is_number(),
             "{}: a corner must be [x, y, z]", where);
  return {node[0].get<double>(), node[1].get<double>(), node[2].get<double>()};
}

}  // namespace

std::vector<SupportRect> BoxSupportRects(const Bounds3& bounds, double margin,
                                         double pixels_per_m) {
  CheckInput(!bounds.isEmpty() && margin >= 0 && pixels_per_m > 0,
             "box support rectangles need a non-empty box, margin {} >= 0 and {} px/m > 0", margin,
             pixels_per_m);
  const double grow = margin * bounds.diagonal().norm();
  const Vec3 lo = bounds.min() - Vec3::Constant(grow), hi = bounds.max() + Vec3::Constant(grow);
  const Vec3 size = hi - lo;
  std::vector<SupportRect> rects;
  for (int axis = 0; axis < 3; ++axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      // Face on the +axis side: a × b = +axis; on the −axis side swap the edges.
      Vec3 origin = lo;
      if (side == 0) origin[axis] = hi[axis];
      Vec3 edge_a = Vec3::Zero(), edge_b = Vec3::Zero();
      edge_a[side == 0 ? a : b] = size[side == 0 ? a : b];
      edge_b[side == 0 ? b : a] = size[side == 0 ? b : a];
      SupportRect rect;
      rect.rectangle = {origin, edge_a, edge_b};
      const double width_px = edge_a.norm() * pixels_per_m,
                   height_px = edge_b.norm() * pixels_per_m;
      CheckInput(std::max(width_px, height_px) <= raysets::kMaxSpiralTextureSide,
                 "{} px/m makes a {:.0f} x {:.0f} px rectangle, beyond the limit of {} px a side",
                 pixels_per_m, width_px, height_px, raysets::kMaxSpiralTextureSide);
      rect.width_px = std::max(1, int(std::lround(width_px)));
      rect.height_px = std::max(1, int(std::lround(height_px)));
      rects.push_back(rect);
    }
  }
  return rects;
}

void SetPerspectiveCentres(double distance_m, std::vector<SupportRect>* rects) {
  CheckInput(std::isfinite(distance_m) && distance_m > 0,
             "perspective centre distance {} m must be positive", distance_m);
  for (SupportRect& rect : *rects)
    rect.centre_of_projection = rect.rectangle.At(0.5, 0.5) + distance_m * rect.rectangle.normal();
}

std::vector<SupportRect> ReadSupportRects(const std::string& path) {
  std::ifstream file(path);
  CheckInput(file.good(), "{}: cannot open the support rectangles", path);
  nlohmann::json json;
  try {
    file >> json;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: malformed JSON: {}", path, e.what()));
  }
  CheckInput(json.is_object() && json.contains("rectangles") && json["rectangles"].is_array() &&
                 !json["rectangles"].empty(),
             "{}: expected {{\"rectangles\": [...]}} with at least one rectangle", path);
  std::vector<SupportRect> rects;
  for (std::size_t r = 0; r < json["rectangles"].size(); ++r) {
    const nlohmann::json& node = json["rectangles"][r];
    const std::string where = fmt::format("{}: rectangle {}", path, r);
    CheckInput(node.is_object() && node.contains("corners") && node["corners"].is_array() &&
                   node["corners"].size() == 4,
               "{}: needs \"corners\": four [x, y, z]", where);
    std::array<Vec3, 4> p;
    for (int c = 0; c < 4; ++c) p[c] = ReadCorner(node["corners"][c], where);
    SupportRect rect;
    rect.rectangle = {p[0], p[1] - p[0], p[3] - p[0]};
    rect.rectangle.Check(where);
    const double size = std::max(rect.rectangle.a_axis.norm(), rect.rectangle.b_axis.norm());
    CheckInput(
        (p[2] - (p[1] + p[3] - p[0])).norm() <= 1e-6 * size &&
            std::abs(rect.rectangle.a_axis.normalized().dot(rect.rectangle.b_axis.normalized())) <=
                1e-6,
        "{}: corners are not a rectangle (p2 must be p1 + p3 - p0, edges perpendicular)", where);
    CheckInput(node.contains("resolution") && node["resolution"].is_array() &&
                   node["resolution"].size() == 2 && node["resolution"][0].is_number_integer() &&
                   node["resolution"][1].is_number_integer(),
               "{}: needs \"resolution\": [M, N] in pixels", where);
    if (node.contains("centre_of_projection"))
      rect.centre_of_projection = ReadCorner(node["centre_of_projection"], where);
    rect.width_px = node["resolution"][0].get<int>();
    rect.height_px = node["resolution"][1].get<int>();
    CheckInput(
        rect.width_px > 0 && rect.height_px > 0 && rect.width_px <= 8192 && rect.height_px <= 8192,
        "{}: resolution {}x{} must lie in [1, 8192]", where, rect.width_px, rect.height_px);
    rects.push_back(rect);
  }
  return rects;
}

void CheckEnclosesObject(const std::vector<SupportRect>& rects, const scene::Scene& scene) {
  CheckInput(!rects.empty(), "no support rectangles");
  const double tolerance = 1e-6 * std::max(1.0, scene.bounds().diagonal().norm());
  for (std::size_t r = 0; r < rects.size(); ++r) {
    const raysets::ParametricPlane& rect = rects[r].rectangle;
    const Vec3 normal = rect.normal();
    const double a2 = rect.a_axis.squaredNorm(), b2 = rect.b_axis.squaredNorm();
    const std::optional<Vec3>& centre = rects[r].centre_of_projection;
    const double centre_height = centre ? normal.dot(*centre - rect.origin) : 1;
    CheckInput(centre_height > tolerance,
               "support rectangle {}: the centre of projection lies {:.4g} m behind it, it must "
               "lie in front",
               r, -centre_height);
    for (const TriangleMesh& mesh : scene.meshes()) {
      for (const Vec3& v : mesh.vertices) {
        const double in_front = normal.dot(v - rect.origin);
        // The vertex's point on the rectangle's plane along its layered-depth-image ray.
        const Vec3 on_plane =
            centre ? Vec3(*centre + centre_height / (centre_height - in_front) * (v - *centre)) : v;
        const Vec3 offset = on_plane - rect.origin;
        const double a = rect.a_axis.dot(offset) / a2, b = rect.b_axis.dot(offset) / b2;
        const double slack = tolerance / std::sqrt(std::min(a2, b2));
        CheckInput(
            in_front <= tolerance && a >= -slack && a <= 1 + slack && b >= -slack && b <= 1 + slack,
            "support rectangle {} does not enclose the object: vertex ({:.4g}, {:.4g}, "
            "{:.4g}) lies {:.4g} m in front of it at rectangle coordinates ({:.3g}, {:.3g})",
            r, v.x(), v.y(), v.z(), std::max(0.0, in_front), a, b);
      }
    }
  }
}

void PhotoRigOptions::Check() const {
  CheckInput(count > 0 && width > 0 && height > 0 && distance_factor > 1,
             "photo rig: {} photos of {}x{} at {} radii need positive sizes and a factor > 1",
             count, width, height, distance_factor);
}

std::vector<PinholeCamera> CamerasAround(const Bounds3& bounds, const PhotoRigOptions& options) {
  options.Check();
  const Vec3 centre = bounds.center();
  const double radius = 0.5 * bounds.diagonal().norm();
  const double distance = options.distance_factor * radius;
  // The bounding sphere's half-angle, with 5 % room.
  const double half_angle = 1.05 * std::asin(1 / options.distance_factor);
  Intrinsics intrinsics;
  intrinsics.width = options.width;
  intrinsics.height = options.height;
  intrinsics.fx = intrinsics.fy =
      0.5 * std::min(options.width, options.height) / std::tan(half_angle);
  intrinsics.cx = 0.5 * options.width;
  intrinsics.cy = 0.5 * options.height;
  std::vector<PinholeCamera> cameras;
  const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
  for (int i = 0; i < options.count; ++i) {
    const double z = 1 - (2 * i + 1.0) / options.count;
    const double r = std::sqrt(std::max(0.0, 1 - z * z));
    const Vec3 direction(r * std::cos(golden * i), r * std::sin(golden * i), z);
    const Vec3 up = std::abs(z) > 0.99 ? Vec3::UnitY() : Vec3::UnitZ();
    const Vec3 position = centre + distance * direction;
    cameras.emplace_back(intrinsics, LookAt(position, centre, up));
  }
  return cameras;
}

std::vector<Photo> RenderPhotosAround(const scene::Scene& scene, const PhotoRigOptions& options) {
  std::vector<Photo> photos;
  const scene::ShadingOptions shading;
  Progress progress("spiral: photos", options.count);
  for (const PinholeCamera& camera : CamerasAround(scene.bounds(), options)) {
    const scene::RenderedView view = scene::RenderPinhole(scene, camera, shading);
    photos.push_back({camera, LinearToSrgb8(view.color)});
    progress.Advance();
  }
  return photos;
}

std::vector<PinholeCamera> HeldOutCameras(const Bounds3& bounds, int count, int size_px,
                                          unsigned seed) {
  CheckInput(count > 0 && size_px > 0, "held-out views: {} views of {} px must be positive", count,
             size_px);
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  const Vec3 centre = bounds.center();
  const double radius = 0.5 * bounds.diagonal().norm();
  Intrinsics intrinsics;
  intrinsics.width = intrinsics.height = size_px;
  intrinsics.fx = intrinsics.fy = 0.5 * size_px / std::tan(1.1 * std::asin(1 / 2.5));
  intrinsics.cx = intrinsics.cy = 0.5 * size_px;
  std::vector<PinholeCamera> cameras;
  for (int i = 0; i < count; ++i) {
    const Vec3 d = Vec3(normal(rng), normal(rng), normal(rng)).normalized();
    cameras.emplace_back(intrinsics,
                         LookAt(centre + 2.5 * radius * d, centre,
                                std::abs(d.z()) > 0.99 ? Vec3::UnitY() : Vec3::UnitZ()));
  }
  return cameras;
}

void BuildOptions::Check() const {
  raysets::CheckSpiralK(k);
  CheckInput(max_layers >= 1 && max_layers <= 255, "max_layers {} must lie in [1, 255]",
             max_layers);
  CheckInput(zero_level <= 255, "zero-difference level {} must be at most 255", zero_level);
}

SpiralObject BuildSpiralObject(const scene::Scene& scene, const std::vector<SupportRect>& rects,
                               const std::vector<Photo>& photos, const BuildOptions& options) {
  options.Check();
  CheckInput(!photos.empty(), "spiral textures need at least one photo of the object");
  CheckEnclosesObject(rects, scene);
  return Builder(scene, rects, photos, options).Build();
}

scene::Material ShinyMaterial() {
  scene::Material material;
  material.diffuse = scene::Texture::Noise(Vec3(0.75, 0.45, 0.2), Vec3(0.3, 0.45, 0.7), 0.25, 3);
  material.specular = Vec3::Constant(0.35);
  material.shininess = 60;
  return material;
}

scene::Scene MakeShinyObjectScene(const std::string& mesh_path, char up_axis) {
  TriangleMesh mesh = scene::LoadMesh(mesh_path);
  scene::MeshPlacement placement;
  placement.up_axis = up_axis;
  placement.height_m = 1.0;
  scene::PlaceMesh(placement, &mesh);
  scene::Scene scene;
  scene.AddMesh(std::move(mesh), ShinyMaterial(), "object");
  scene.AddLight(scene::Light::Point(Vec3(2.5, -3, 3), Vec3::Constant(30)));
  scene.AddLight(scene::Light::Point(Vec3(-3, 1.5, 2), Vec3::Constant(15)));
  scene.AddLight(scene::Light::Directional(Vec3(0.3, 0.6, -1), Vec3::Constant(1.2)));
  scene.SetAmbient(Vec3::Constant(0.12));
  scene.Commit();
  return scene;
}

}  // namespace rayset::spiral

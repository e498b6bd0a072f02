#include "rayset/spiral/spiral_build.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"
#include "rayset/core/progress.h"
#include "rayset/raysets/spiral_texture.h"
#include "rayset/spiral/ldi_surface.h"

namespace rayset::spiral {
namespace {

using scene::Bounds3;
using scene::TriangleMesh;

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
    // The surfaces the renderer interpolates the diffuse colour over (ldi_surface.h).
    for (const SpiralTextureData& texture : object.textures) {
      const raysets::ParametricPlane& rect = texture.geometry.rectangle();
      surfaces_.push_back(TriangulateLayers(texture.ldi, rect.a_axis.norm() / texture.ldi.width,
                                            rect.b_axis.norm() / texture.ldi.height));
    }
    for (SpiralTextureData& texture : object.textures) {
      BuildViewDependentImages(object, &texture);
      texture.code = EncodeRaw(texture.vd);
    }
    return object;
  }

 private:
  // The unit winding normal (v1 − v0) × (v2 − v0) of the mesh triangle hit, oriented; zero for
  // analytic objects. The scene reports normals turned towards the ray, so the front-facing test
  // of 4.2.4 needs the mesh's own orientation.
  Vec3 WindingNormal(const scene::SurfaceHit& hit) const {
    const scene::Scene::Object& object = scene_.objects()[hit.object_id];
    if (object.kind != scene::Scene::ObjectKind::kMesh) return Vec3::Zero();
    const TriangleMesh& mesh = scene_.meshes()[object.index];
    const Eigen::Vector3i& t = mesh.triangles[hit.primitive_id];
    const Vec3& a = mesh.vertices[t[0]];
    return orientation_ * (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).normalized();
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
    std::vector<std::vector<std::uint16_t>> codes(std::size_t(width) * height);
    std::vector<std::vector<std::uint8_t>> colours(codes.size());
    Progress progress("spiral: layered depth image", height);
    ParallelFor(0, height, [&](std::int64_t j) {
      for (int i = 0; i < width; ++i) {
        // The front-facing intersections of the ray through rectangle point (a, b): along
        // −normal, or from the centre of projection through it.
        const auto cast = [&](double a, double b) {
          std::vector<Layer> layers;
          const Vec3 start = rect.At(a, b);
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
            if (front)
              layers.push_back({inward.dot(hit.point - rect.origin), hit.point, hit.normal});
            origin = hit.point + epsilon_m_ * direction;
          }
          return layers;
        };
        std::vector<Layer> layers = cast((i + 0.5) / width, (j + 0.5) / height);
        // A ray through a vertex where many triangles meet (a pole) can slip between them; a
        // ray a thousandth of a pixel beside it does not, and samples the same point.
        if (layers.empty()) layers = cast((i + 0.501) / width, (j + 0.501) / height);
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
  // normal is closest to the surface normal (4.2.4), as the renderer interpolates it: over the
  // triangle of its surface under the point (the one nearest in depth, within a pitch); else the
  // layer nearest in depth in the pixel or its 8 neighbours.
  bool DiffuseFromLayers(const SpiralObject& object, const Vec3& point, const Vec3& normal,
                         std::array<float, 3>* rgb) const {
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
    const double depth = -local.z();
    // The cell of the point between pixel centres, and where in it.
    const LdiSurface& surface = surfaces_[best_texture];
    const double cell_x = on_rect.x() / pitch_x - 0.5, cell_y = on_rect.y() / pitch_y - 0.5;
    const int cx = int(std::floor(cell_x)), cy = int(std::floor(cell_y));
    if (cx >= 0 && cy >= 0 && cx < surface.cells_x && cy < surface.cells_y) {
      const std::size_t c = std::size_t(cy) * surface.cells_x + cx;
      double nearest = std::max(pitch_x, pitch_y);
      for (std::uint32_t t = surface.offsets[c]; t < surface.offsets[c + 1]; ++t) {
        const LdiTriangle& triangle = surface.triangles[t];
        const std::array<double, 3> w = TriangleWeights(triangle, cell_x - cx, cell_y - cy);
        if (w[0] < -1e-9 || w[1] < -1e-9 || w[2] < -1e-9) continue;
        double interpolated = 0;
        for (int k = 0; k < 3; ++k) interpolated += w[k] * ldi.Depth(int(triangle.layer[k]));
        if (std::abs(interpolated - depth) >= nearest) continue;
        nearest = std::abs(interpolated - depth);
        for (int ch = 0; ch < 3; ++ch) {
          (*rgb)[ch] = 0;
          for (int k = 0; k < 3; ++k)
            (*rgb)[ch] += float(std::max(0.0, w[k]) * ldi.rgb[3 * triangle.layer[k] + ch]);
        }
      }
      if (nearest < std::max(pitch_x, pitch_y)) return true;
    }
    const int px = int(std::floor(on_rect.x() / pitch_x)),
              py = int(std::floor(on_rect.y() / pitch_y));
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
            for (int ch = 0; ch < 3; ++ch) (*rgb)[ch] = ldi.rgb[3 * l + ch];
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
        std::array<float, 3> diffuse;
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
  std::vector<LdiSurface> surfaces_;  // per texture, once its layered depth image is built
  double orientation_ = 1;
  double scale_m_ = 1;
  double epsilon_m_ = 1e-6;
};

}  // namespace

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

}  // namespace rayset::spiral

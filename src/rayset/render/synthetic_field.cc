#include "rayset/render/synthetic_field.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"

namespace rayset::render {

namespace {

// A smooth, busy RGB texture in [0.08, 0.92]: a few sinusoids of different orientations.
void Texture(double s, double t, double frequency, int seed, float* rgb) {
  const double w = 2 * std::numbers::pi * frequency;
  for (int c = 0; c < 3; ++c) {
    const double phase = 1.7 * (seed * 3 + c);
    const double value = 0.5 + 0.2 * std::sin(w * s + phase) +
                         0.15 * std::sin(w * (0.6 * s + 0.8 * t) * 1.9 + 2 * phase) +
                         0.07 * std::sin(w * t * 3.1 - phase);
    rgb[c] = float(std::clamp(value, 0.08, 0.92));
  }
}

}  // namespace

void SyntheticFieldScene::AddRectangle(const Vec3& centre, const Vec3& a, const Vec3& b,
                                       double half_a, double half_b, double frequency, int seed) {
  rectangles_.push_back({centre, a.normalized(), b.normalized(), half_a, half_b, frequency, seed});
}

void SyntheticFieldScene::AddSphere(const Vec3& centre, double radius, double frequency, int seed) {
  spheres_.push_back({centre, radius, frequency, seed});
}

void SyntheticFieldScene::Render(const PinholeCamera& camera, ImageF* color,
                                 ImageF* depth_z) const {
  const int w = camera.width(), h = camera.height();
  *color = ImageF(w, h, 3, 0.f);
  *depth_z = ImageF(w, h, 1, std::numeric_limits<float>::infinity());
  const Vec3 o = camera.center();
  const Vec3 forward = camera.forward();
  ParallelFor(0, h, [&](std::int64_t y) {
    for (int x = 0; x < w; ++x) {
      const Vec3 d = camera.world_from_cam().linear() * camera.PixelDirectionCam(x + 0.5, y + 0.5);
      double best = std::numeric_limits<double>::infinity();
      float rgb[3] = {0, 0, 0};
      for (const Rectangle& r : rectangles_) {
        const Vec3 n = r.a.cross(r.b);
        const double denominator = n.dot(d);
        if (std::abs(denominator) < 1e-12) continue;
        const double t = n.dot(r.centre - o) / denominator;
        if (t <= 1e-9 || t >= best) continue;
        const Vec3 p = o + t * d - r.centre;
        const double s = p.dot(r.a), q = p.dot(r.b);
        if (std::abs(s) > r.half_a || std::abs(q) > r.half_b) continue;
        best = t;
        Texture(s, q, r.frequency, r.seed, rgb);
      }
      for (const Sphere& sphere : spheres_) {
        const Vec3 oc = o - sphere.centre;
        const double a = d.squaredNorm(), b = 2 * oc.dot(d),
                     c = oc.squaredNorm() - sphere.radius * sphere.radius;
        const double disc = b * b - 4 * a * c;
        if (disc <= 0) continue;
        const double t = (-b - std::sqrt(disc)) / (2 * a);
        if (t <= 1e-9 || t >= best) continue;
        best = t;
        const Vec3 p = (o + t * d - sphere.centre) / sphere.radius;
        Texture(sphere.radius * std::atan2(p.z(), p.x()), sphere.radius * std::asin(p.y()),
                sphere.frequency, sphere.seed, rgb);
      }
      if (!std::isfinite(best)) continue;
      std::copy(rgb, rgb + 3, color->pixel(x, int(y)));
      depth_z->at(x, int(y)) = float(best * d.dot(forward));
    }
  });
}

SyntheticFieldScene SyntheticFieldScene::Layers() {
  SyntheticFieldScene scene;
  const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY();
  scene.AddRectangle({0, 0, 12}, x, y, 40, 40, 0.6, 1);
  scene.AddRectangle({-0.6, 0.2, 7.5}, x, y, 1.4, 1.1, 1.3, 2);
  scene.AddRectangle({0.9, -0.3, 5}, x, y, 0.8, 0.7, 2.0, 3);
  return scene;
}

SyntheticFieldScene SyntheticFieldScene::Object() {
  SyntheticFieldScene scene;
  scene.AddSphere(Vec3::Zero(), 1.0, 1.5, 4);
  const Vec3 y = Vec3::UnitY();
  for (int i = 0; i < 4; ++i) {
    const double angle = i * std::numbers::pi / 2;
    const Vec3 normal(std::cos(angle), 0, std::sin(angle));
    scene.AddRectangle(6 * normal, normal.cross(y), y, 6, 6, 0.5, 5 + i);
  }
  return scene;
}

Intrinsics SyntheticFieldIntrinsics(int width) {
  Intrinsics k;
  k.width = width;
  k.height = width * 3 / 4;
  k.fx = k.fy = 0.75 * width;
  k.cx = 0.5 * width;
  k.cy = 0.5 * k.height;
  return k;
}

std::vector<PinholeCamera> PlanarGridCameras(int columns, int rows, double spacing,
                                             const Intrinsics& intrinsics) {
  std::vector<PinholeCamera> cameras;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      Isometry3 pose = Isometry3::Identity();
      pose.translation() = Vec3(c * spacing, r * spacing, 0);
      cameras.emplace_back(intrinsics, pose);
    }
  return cameras;
}

std::vector<PinholeCamera> CylinderGridCameras(int columns, int rows, double radius, double arc_rad,
                                               double height_step, bool inward,
                                               const Intrinsics& intrinsics) {
  std::vector<PinholeCamera> cameras;
  const double step = columns > 1 ? arc_rad / (columns - 1) : 0;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const double angle = -0.5 * arc_rad + c * step;
      const Vec3 centre(radius * std::sin(angle), r * height_step, -radius * std::cos(angle));
      const Vec3 outward = Vec3(centre.x(), 0, centre.z()).normalized();
      const Vec3 target = centre + (inward ? -outward : outward);
      cameras.emplace_back(intrinsics, LookAt(centre, target, -Vec3::UnitY()));
    }
  return cameras;
}

CameraField MakeSyntheticField(const SyntheticFieldScene& scene,
                               const std::vector<PinholeCamera>& cameras, bool with_disparities) {
  std::vector<ImageF> colors(cameras.size()), depths(cameras.size());
  for (std::size_t i = 0; i < cameras.size(); ++i) scene.Render(cameras[i], &colors[i], &depths[i]);
  std::vector<std::optional<std::array<int, 2>>> grid(cameras.size());
  if (!with_disparities) return CameraField(cameras, std::move(colors), {}, std::nullopt, grid);
  // The baseline is the field's, known only once its layout is fitted.
  const CameraField layout_only(cameras, colors, {}, std::nullopt, grid);
  const double baseline = layout_only.baseline();
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    ImageF& map = depths[i];
    const double f = cameras[i].intrinsics().fx;
    for (int y = 0; y < map.height(); ++y)
      for (int x = 0; x < map.width(); ++x) {
        const float z = map.at(x, y);
        map.at(x, y) =
            std::isfinite(z) ? float(f * baseline / z) : std::numeric_limits<float>::infinity();
      }
  }
  return CameraField(cameras, std::move(colors), std::move(depths), std::nullopt, grid);
}

}  // namespace rayset::render

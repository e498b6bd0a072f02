#include "rayset/morph/traced/morph_traced_scene.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/parallel.h"
#include "rayset/scene/camera_render.h"

namespace rayset::morph {
namespace {

using scene::Box;
using scene::Light;
using scene::Material;
using scene::Rectangle;
using scene::Texture;

constexpr double kCameraY = -3;
constexpr double kCameraZ = 1;

Material Matte(const Texture& texture) {
  Material material;
  material.diffuse = texture;
  return material;
}

Box TurnedBox(const Vec3& center, const Vec3& half_size_m, double yaw_deg) {
  Box box;
  box.center = center;
  box.half_size_m = half_size_m;
  box.world_from_box =
      Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180, Vec3::UnitZ()).toRotationMatrix();
  return box;
}

std::vector<Vec3> Corners(const Rectangle& r) {
  return {r.corner, r.corner + r.edge_u, r.corner + r.edge_u + r.edge_v, r.corner + r.edge_v};
}

// The control features of a box face: its two mid-lines. A face turned away from the image plane
// maps from A to B by a homography, which Beier–Neely warping with the boundary segments alone
// follows only approximately (at 160x120 the mid-lines raise the morph by 1.5 dB; the diagonals
// as well add 0.04 dB).
std::vector<std::pair<Vec3, Vec3>> MidLines(const Rectangle& r) {
  const Vec3 centre = r.corner + 0.5 * (r.edge_u + r.edge_v);
  return {{centre - 0.5 * r.edge_u, centre + 0.5 * r.edge_u},
          {centre - 0.5 * r.edge_v, centre + 0.5 * r.edge_v}};
}

// The camera at x with the given intrinsics, looking along +y with z up in the image.
PinholeCamera CameraAtX(const Intrinsics& intrinsics, double x) {
  const Vec3 center(x, kCameraY, kCameraZ);
  return PinholeCamera(intrinsics, LookAt(center, center + Vec3::UnitY(), Vec3::UnitZ()));
}

Intrinsics IntrinsicsFor(const TracedMorphSceneOptions& o, int scale) {
  Intrinsics k;
  k.width = o.width * scale;
  k.height = o.height * scale;
  k.fx = k.fy = k.width / 2.0 / std::tan(o.fov_deg * std::numbers::pi / 360);
  k.cx = k.width / 2.0;
  k.cy = k.height / 2.0;
  return k;
}

// The mean of each scale × scale block.
ImageF BoxDownsample(const ImageF& image, int scale) {
  ImageF out(image.width() / scale, image.height() / scale, image.channels());
  const float weight = 1.f / float(scale * scale);
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x)
      for (int c = 0; c < image.channels(); ++c) {
        float sum = 0;
        for (int j = 0; j < scale; ++j)
          for (int i = 0; i < scale; ++i) sum += image.at(x * scale + i, y * scale + j, c);
        out.at(x, y, c) = sum * weight;
      }
  return out;
}

}  // namespace

void TracedMorphSceneOptions::Check() const {
  CheckInput(width > 0 && height > 0 && supersampling > 0,
             "traced morph scene: size {}x{} and supersampling {} must be positive", width, height,
             supersampling);
  CheckInput(fov_deg > 0 && fov_deg < 180,
             "traced morph scene: field of view {} deg outside (0, 180)", fov_deg);
  CheckInput(baseline_m > 0, "traced morph scene: baseline {} m must be positive", baseline_m);
}

PinholeCamera MorphTracedScene::CameraAt(double t) const {
  return CameraAtX(IntrinsicsFor(options, 1), (t - 0.5) * options.baseline_m);
}

ImageU8 MorphTracedScene::RenderAt(double t) const {
  const int s = options.supersampling;
  const PinholeCamera fine = CameraAtX(IntrinsicsFor(options, s), (t - 0.5) * options.baseline_m);
  const scene::RenderedView view = scene::RenderPinhole(scene, fine, scene::ShadingOptions{});
  return LinearToSrgb8(BoxDownsample(view.color, s));
}

ImageU8 MorphTracedScene::OneViewOnlyMask(double t) const {
  const PinholeCamera camera = CameraAt(t), view_a = CameraAt(0), view_b = CameraAt(1);
  ImageU8 mask(options.width, options.height, 1);
  ParallelFor(0, options.height, [&](std::int64_t y) {
    for (int x = 0; x < options.width; ++x) {
      const scene::SurfaceHit hit = scene.Intersect(camera.PixelRay(x + 0.5, y + 0.5));
      if (hit.object_id < 0) continue;
      bool in_both_frames = true, hidden = false;
      for (const PinholeCamera* reference : {&view_a, &view_b}) {
        Vec2 pixel;
        in_both_frames = in_both_frames && reference->Project(hit.point, &pixel) &&
                         pixel.x() >= 0 && pixel.y() >= 0 && pixel.x() < options.width &&
                         pixel.y() < options.height;
        const Vec3 to_point = hit.point - reference->center();
        const double distance = to_point.norm();
        // Embree tests occlusion in single precision: stop 0.1 mm per metre short of the point.
        hidden = hidden ||
                 scene.Occluded(reference->center(), to_point / distance, distance * (1 - 1e-4));
      }
      if (in_both_frames && hidden) mask.at(x, int(y)) = 255;
    }
  });
  return mask;
}

MorphTracedScene MakeTracedMorphScene(const TracedMorphSceneOptions& options) {
  options.Check();
  MorphTracedScene traced;
  traced.options = options;
  scene::Scene& scene = traced.scene;

  Rectangle wall;
  wall.corner = Vec3(-5, 3, -2.5);
  wall.edge_u = Vec3(10, 0, 0);
  wall.edge_v = Vec3(0, 0, 7);
  scene.AddRectangle(
      wall, Matte(Texture::Noise(Vec3(0.25, 0.32, 0.5), Vec3(0.85, 0.78, 0.6), 0.4, 5)), "wall");
  const Box near_box = TurnedBox(Vec3(-0.1, -0.7, 0.75), Vec3::Constant(0.32), 35);
  scene.AddBox(
      near_box,
      Matte(Texture::Stripes(Vec3(0.9, 0.75, 0.2), Vec3(0.15, 0.45, 0.3), 0.18, Vec3(1, 1, 0))),
      "near box");
  const Box far_box = TurnedBox(Vec3(0.4, 1, 1), Vec3(0.3, 0.3, 0.55), -30);
  scene.AddBox(far_box, Matte(Texture::Checker(Vec3(0.8, 0.25, 0.2), Vec3(0.95, 0.9, 0.85), 0.12)),
               "far box");
  scene.AddLight(Light::Directional(Vec3(0.25, 1, -0.35), Vec3::Constant(2.2)));
  scene.AddLight(Light::Point(Vec3(-1.5, -2, 2.5), Vec3(7, 6.5, 6)));
  scene.SetAmbient(Vec3::Constant(0.1));
  scene.Commit();

  // The regions: every face whose front camera A sees, the wall last (its order is immaterial:
  // the depth order comes from the geometry).
  const PinholeCamera view_a = traced.CameraAt(0);
  const std::pair<const char*, const Box*> boxes[] = {{"near box", &near_box},
                                                      {"far box", &far_box}};
  for (const auto& [name, box] : boxes) {
    for (int f = 0; f < 6; ++f) {
      const Rectangle face = box->Face(f);
      if (face.normal().dot(view_a.center() - face.corner) > 0)
        traced.polygons.push_back(
            {fmt::format("{} face {}", name, f), Corners(face), MidLines(face)});
    }
  }
  traced.polygons.push_back({"wall", Corners(wall)});
  traced.regions =
      MorphRegionsFromPolygons(traced.polygons, {view_a, traced.CameraAt(0.5), traced.CameraAt(1)});
  traced.a = traced.RenderAt(0);
  traced.b = traced.RenderAt(1);
  return traced;
}

}  // namespace rayset::morph

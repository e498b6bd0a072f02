#include "rayset/capture/testing.h"

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include <filesystem>

#include <fmt/format.h>

#include "rayset/capture/vanishing_points.h"
#include "rayset/core/io/image_io.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/camera_rig.h"
#include "rayset/scene/default_scene.h"

namespace rayset::capture::testing {

Intrinsics CentredIntrinsics(int width, int height, double focal_px, double k1, double k2) {
  Intrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = focal_px;
  k.cx = 0.5 * width;
  k.cy = 0.5 * height;
  k.k1 = k1;
  k.k2 = k2;
  return k;
}

RenderedRig RenderStaticRig(int cols, int rows, double spacing_m, const Intrinsics& intrinsics,
                            double max_angle_deg, unsigned seed) {
  static const scene::SceneSetup setup = scene::MakeDefaultScene();
  scene::CameraRigOptions options;
  options.cols = cols;
  options.rows = rows;
  options.spacing_m = spacing_m;
  options.width = intrinsics.width;
  options.height = intrinsics.height;
  options.focal_px = intrinsics.fx;
  options.target = setup.view_target;
  options.distance_m = setup.view_distance_m;
  const scene::CameraRig grid = scene::MakeCameraRig(options);
  RenderedRig out;
  out.rig.fps = 30;
  out.rig.spacing_m = {spacing_m, spacing_m};
  out.rig.cols = cols;
  out.rig.rows = rows;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-max_angle_deg * M_PI / 180,
                                               max_angle_deg * M_PI / 180);
  for (std::size_t i = 0; i < grid.cameras.size(); ++i) {
    RigCamera camera;
    camera.grid = grid.grid[i];
    out.rig.cameras.push_back(camera);
    // The grid's cameras are parallel: their common axes are the rig frame (OpenCV axes).
    const Eigen::Matrix3d rig_from_cam = (Eigen::AngleAxisd(angle(rng), Vec3::UnitX()) *
                                          Eigen::AngleAxisd(angle(rng), Vec3::UnitY()) *
                                          Eigen::AngleAxisd(angle(rng), Vec3::UnitZ()))
                                             .toRotationMatrix();
    Isometry3 world_from_cam = grid.cameras[i].world_from_cam();
    world_from_cam.linear() = world_from_cam.linear() * rig_from_cam;
    const PinholeCamera turned(intrinsics, world_from_cam);
    out.rig_from_cam.push_back(rig_from_cam);
    out.pictures.push_back(
        LinearToSrgb8(scene::RenderPinhole(setup.scene, turned, {}, "", 2).color));
  }
  return out;
}

MovingRig WriteMovingRig(const std::string& dir, int cols, int rows, const Intrinsics& intrinsics,
                         int num_pictures, const std::vector<double>& offset_s,
                         double ball_radius_m) {
  const double spacing = 0.1;
  const RenderedRig rendered = RenderStaticRig(cols, rows, spacing, intrinsics, 0, 1);
  MovingRig out;
  out.rig = rendered.rig;
  out.intrinsics = intrinsics;
  out.offset_s = offset_s;
  const double fps = out.rig.fps;
  // The ball's centre at rig time t: a Lissajous path of about a metre, a few pixels per frame.
  const auto ball_at = [&](double t) {
    return Vec3(spacing + 0.6 * std::sin(1.3 * t), spacing + 0.35 * std::sin(2.1 * t + 0.7),
                2.5 + 0.3 * std::sin(0.9 * t));
  };
  for (std::size_t i = 0; i < out.rig.cameras.size(); ++i) {
    RigCamera& camera = out.rig.cameras[i];
    const std::string folder =
        (std::filesystem::path(dir) / fmt::format("c{}_r{}", camera.grid[0], camera.grid[1]))
            .string();
    std::filesystem::create_directories(folder);
    camera.images_glob = folder + "/*.png";
    camera.intrinsics = intrinsics;
    const Vec3 centre(camera.grid[0] * spacing, camera.grid[1] * spacing, 0);
    for (int k = 0; k < num_pictures; ++k) {
      const Vec3 p = ball_at(k / fps + offset_s[i]) - centre;
      const double u = intrinsics.fx * p.x() / p.z() + intrinsics.cx;
      const double v = intrinsics.fy * p.y() / p.z() + intrinsics.cy;
      const double radius = intrinsics.fx * ball_radius_m / p.z();
      ImageU8 picture = rendered.pictures[i].Clone();
      for (int y = std::max(0, int(v - radius - 2));
           y < std::min(picture.height(), int(v + radius + 2)); ++y)
        for (int x = std::max(0, int(u - radius - 2));
             x < std::min(picture.width(), int(u + radius + 2)); ++x) {
          // Coverage of the pixel by the disc from 4x4 samples; a shaded ball (brighter up left).
          int inside = 0;
          for (int s = 0; s < 16; ++s) {
            const double dx = x + (s % 4 + 0.5) / 4 - u, dy = y + (s / 4 + 0.5) / 4 - v;
            inside += dx * dx + dy * dy <= radius * radius;
          }
          if (inside == 0) continue;
          const double a = inside / 16.0;
          const double shade = 0.6 + 0.4 * std::clamp(-(x - u + y - v) / (2 * radius), -1.0, 1.0);
          const double color[3] = {250 * shade, 200 * shade, 40 * shade};
          for (int c = 0; c < 3; ++c)
            picture.at(x, y, c) =
                std::uint8_t(std::lround((1 - a) * picture.at(x, y, c) + a * color[c]));
        }
      WriteImage(fmt::format("{}/{:04d}.png", folder, k), picture);
    }
  }
  return out;
}

double MaxRotationErrorDeg(const std::vector<Eigen::Matrix3d>& estimate,
                           const std::vector<Eigen::Matrix3d>& truth) {
  // The global G minimising Σ |G E_i − T_i|²: the rotation nearest Σ T_i E_iᵀ.
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < truth.size(); ++i) sum += truth[i] * estimate[i].transpose();
  const Eigen::Matrix3d global = NearestRotation(sum);
  double worst = 0;
  for (std::size_t i = 0; i < truth.size(); ++i)
    worst = std::max(worst, Eigen::AngleAxisd(truth[i].transpose() * global * estimate[i]).angle());
  return worst * 180 / M_PI;
}

double UndistortionRmsPx(const Intrinsics& estimate, const Intrinsics& truth) {
  const PinholeCamera estimated(estimate, Isometry3::Identity()),
      true_camera(truth, Isometry3::Identity());
  double squares = 0;
  int count = 0;
  for (int y = 0; y < truth.height; y += 8)
    for (int x = 0; x < truth.width; x += 8) {
      const Vec3 a = true_camera.PixelDirectionCam(x + 0.5, y + 0.5);
      const Vec3 b = estimated.PixelDirectionCam(x + 0.5, y + 0.5);
      squares += (truth.fx * (a.head<2>() - b.head<2>())).squaredNorm();
      ++count;
    }
  return std::sqrt(squares / count);
}

}  // namespace rayset::capture::testing

#include "rayset/scene/synthetic_rig.h"

#include <cmath>
#include <numbers>
#include <numeric>

#include "rayset/core/error.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/seeded_random.h"

namespace rayset::scene {
namespace {

// A unit vector uniform on the sphere.
Vec3 RandomAxis(SeededRandom* random) {
  const double z = random->Uniform(-1, 1), azimuth = random->Uniform(0, 2 * std::numbers::pi);
  const double r = std::sqrt(std::max(0.0, 1 - z * z));
  return {r * std::cos(azimuth), r * std::sin(azimuth), z};
}

// The rig frame in OpenCV axes (x along the rows, y down, z the viewing direction +y) in the
// world of the scene module (z up).
Mat3 WorldFromRigCv() {
  Mat3 world_from_rig_cv;
  world_from_rig_cv.col(0) = Vec3::UnitX();
  world_from_rig_cv.col(1) = -Vec3::UnitZ();
  world_from_rig_cv.col(2) = Vec3::UnitY();
  return world_from_rig_cv;
}

}  // namespace

void SyntheticRigOptions::Check() const {
  CheckInput(cols >= 1 && rows >= 1 && cols * rows >= 2, "rig grid {}x{} needs at least 2 cameras",
             cols, rows);
  CheckInput(std::isfinite(spacing_x_m) && spacing_x_m > 0 && std::isfinite(spacing_y_m) &&
                 spacing_y_m > 0,
             "rig spacing {} x {} m must be positive", spacing_x_m, spacing_y_m);
  CheckInput(width >= 16 && height >= 16, "image size {}x{} must be at least 16x16", width, height);
  CheckInput(std::isfinite(fx) && fx >= 0 && std::isfinite(fy) && fy >= 0,
             "focal lengths {} and {} px must be positive (0: Appendix B's)", fx, fy);
  CheckInput(std::isfinite(k1) && std::isfinite(k2) && std::abs(k1) <= 1 && std::abs(k2) <= 1,
             "distortion k1 {} and k2 {} must lie in [-1, 1]", k1, k2);
  CheckInput(std::isfinite(fps) && fps > 0 && fps <= 1000, "fps {} must lie in (0, 1000]", fps);
  CheckInput(frames >= 1, "frames {} must be at least 1", frames);
  CheckInput(offsets_s.empty() || offsets_s.size() == std::size_t(cols * rows),
             "{} offsets given for {} cameras", offsets_s.size(), cols * rows);
  for (const double offset : offsets_s)
    CheckInput(std::isfinite(offset), "offset {} s must be finite", offset);
  if (!offsets_s.empty()) {
    const double mean =
        std::accumulate(offsets_s.begin(), offsets_s.end(), 0.0) / double(offsets_s.size());
    CheckInput(std::abs(mean) < 1e-9, "the offsets average {:.6g} s; they must average 0", mean);
  }
  CheckInput(std::isfinite(max_offset_s) && max_offset_s >= 0, "max offset {} s must be >= 0",
             max_offset_s);
  CheckInput(std::isfinite(max_rotation_deg) && max_rotation_deg >= 0 && max_rotation_deg <= 30,
             "max rotation {} deg must lie in [0, 30]", max_rotation_deg);
  CheckInput(target.allFinite(), "rig target must be finite");
  CheckInput(std::isfinite(distance_m) && distance_m > 0, "rig distance {} m must be positive",
             distance_m);
}

double SyntheticRig::FrameTime(int camera, int frame) const {
  return frame / options.fps + cameras.at(std::size_t(camera)).offset_s;
}

SyntheticRig MakeSyntheticRig(const SyntheticRigOptions& options) {
  options.Check();
  SyntheticRig rig;
  rig.options = options;
  Intrinsics& k = rig.intrinsics;
  k.width = options.width;
  k.height = options.height;
  const double sx = options.width / 640.0, sy = options.height / 480.0;
  k.fx = options.fx > 0 ? options.fx : kAppendixBFx * sx;
  k.fy = options.fy > 0 ? options.fy : (options.fx > 0 ? options.fx : kAppendixBFy * sy);
  k.cx = kAppendixBCx * sx;
  k.cy = kAppendixBCy * sy;
  k.k1 = options.k1;
  k.k2 = options.k2;
  k.Check();

  const Mat3 world_from_rig_cv = WorldFromRigCv();
  // DESIGN's rig frame has y up and z backward: the OpenCV axes with y and z flipped.
  rig.world_from_rig.linear() = world_from_rig_cv * Vec3(1, -1, -1).asDiagonal();
  rig.world_from_rig.translation() =
      options.target - options.distance_m * Vec3::UnitY() -
      (options.cols - 1) / 2.0 * options.spacing_x_m * Vec3::UnitX() +
      (options.rows - 1) / 2.0 * options.spacing_y_m * Vec3::UnitZ();

  SeededRandom random(options.seed);
  const int count = options.cols * options.rows;
  std::vector<double> offsets = options.offsets_s;
  if (offsets.empty()) {
    for (int i = 0; i < count; ++i)
      offsets.push_back(random.Uniform(-options.max_offset_s, options.max_offset_s));
    const double mean = std::accumulate(offsets.begin(), offsets.end(), 0.0) / count;
    for (double& offset : offsets) offset -= mean;
  }
  for (int i = 0; i < count; ++i) {
    SyntheticRigCamera camera;
    camera.grid = {i % options.cols, i / options.cols};
    camera.offset_s = offsets[std::size_t(i)];
    const Vec3 axis = RandomAxis(&random);
    const double angle_rad = random.Uniform(-options.max_rotation_deg, options.max_rotation_deg) *
                             std::numbers::pi / 180;
    camera.rig_from_cam = Eigen::AngleAxisd(angle_rad, axis).toRotationMatrix();
    Isometry3 world_from_cam = Isometry3::Identity();
    world_from_cam.linear() = world_from_rig_cv * camera.rig_from_cam;
    world_from_cam.translation() =
        rig.world_from_rig *
        Vec3(camera.grid[0] * options.spacing_x_m, -camera.grid[1] * options.spacing_y_m, 0);
    camera.camera = PinholeCamera(k, world_from_cam);
    rig.cameras.push_back(camera);
  }
  return rig;
}

ImageF RenderRigFrame(Scene* scene, const SyntheticRig& rig, int camera, int frame,
                      const ShadingOptions& shading, int supersampling) {
  const PinholeCamera& pinhole = rig.cameras.at(std::size_t(camera)).camera;
  const double time_s = rig.FrameTime(camera, frame);
  scene->SetTime(time_s);
  if (rig.options.interlacing == Interlacing::kNone)
    return RenderPinhole(*scene, pinhole, shading, "", supersampling).color;
  // Section 6.5.2: the two fields of a frame are taken half a frame apart.
  const int first_row = rig.options.interlacing == Interlacing::kTopFirst ? 0 : 1;
  ImageF color = RenderPinhole(*scene, pinhole, shading, "", supersampling, {first_row, 2}).color;
  scene->SetTime(time_s + 0.5 / rig.options.fps);
  const ImageF second =
      RenderPinhole(*scene, pinhole, shading, "", supersampling, {1 - first_row, 2}).color;
  for (int y = 1 - first_row; y < color.height(); y += 2)
    std::copy(second.row(y), second.row(y) + 3 * color.width(), color.row(y));
  return color;
}

}  // namespace rayset::scene

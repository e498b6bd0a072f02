#include "rayset/render/camera_field_views.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>

#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/pfm.h"
#include "rayset/core/parallel.h"

namespace rayset::render {

ImageF UnitFromU8(const ImageU8& image) {
  ImageF out(image.width(), image.height(), image.channels());
  for (int y = 0; y < image.height(); ++y) {
    const std::uint8_t* src = image.row(y);
    float* dst = out.row(y);
    for (int i = 0; i < image.width() * image.channels(); ++i) dst[i] = src[i] * (1.f / 255.f);
  }
  return out;
}

ImageU8 U8FromUnit(const ImageF& image) {
  ImageU8 out(image.width(), image.height(), image.channels());
  for (int y = 0; y < image.height(); ++y) {
    const float* src = image.row(y);
    std::uint8_t* dst = out.row(y);
    for (int i = 0; i < image.width() * image.channels(); ++i)
      dst[i] = std::uint8_t(std::lround(std::clamp(src[i], 0.f, 1.f) * 255.f));
  }
  return out;
}

CameraField::CameraField(const std::vector<PinholeCamera>& cameras, std::vector<ImageF> colors,
                         std::vector<ImageF> disparities,
                         const std::optional<FieldSurfaceSpec>& spec,
                         const std::vector<std::optional<std::array<int, 2>>>& grid,
                         const raysets::FieldFitOptions& fit) {
  CheckInput(colors.size() == cameras.size(), "camera field: {} images for {} cameras",
             colors.size(), cameras.size());
  CheckInput(disparities.empty() || disparities.size() == cameras.size(),
             "camera field: {} disparity maps for {} cameras", disparities.size(), cameras.size());
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const Intrinsics& k = cameras[i].intrinsics();
    CheckInput(!k.has_distortion(),
               "camera field: frame {} has lens distortion (k1={} k2={} p1={} p2={}); the "
               "renderers need undistorted images",
               i, k.k1, k.k2, k.p1, k.p2);
    CheckInput(colors[i].channels() == 3, "camera field: frame {} image must be RGB", i);
    CheckInput(colors[i].width() == colors[0].width() && colors[i].height() == colors[0].height(),
               "camera field: mixed image sizes: frame 0 is {}x{}, frame {} is {}x{}",
               colors[0].width(), colors[0].height(), i, colors[i].width(), colors[i].height());
    CheckInput(colors[i].width() == k.width && colors[i].height() == k.height,
               "camera field: frame {} image is {}x{} but its camera is {}x{}", i,
               colors[i].width(), colors[i].height(), k.width, k.height);
    if (!disparities.empty())
      CheckInput(disparities[i].channels() == 1 && disparities[i].width() == k.width &&
                     disparities[i].height() == k.height,
                 "camera field: frame {} disparity map is {}x{} with {} channels, not {}x{} with 1",
                 i, disparities[i].width(), disparities[i].height(), disparities[i].channels(),
                 k.width, k.height);
  }
  layout_ = raysets::FitCameraField(cameras, spec, grid, fit);
  views_.resize(cameras.size());
  double focal_sum = 0;
  std::vector<ImageF> maps(disparities.empty() ? 0 : cameras.size());
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const auto [c, r] = layout_.grid[i];
    const std::size_t index = std::size_t(r) * layout_.columns + c;
    FieldView& view = views_[index];
    view.camera = cameras[i];
    view.column = c;
    view.row = r;
    view.color = std::move(colors[i]);
    focal_sum += cameras[i].intrinsics().fx;
    if (!maps.empty()) maps[index] = std::move(disparities[i]);
  }
  focal_px_ = focal_sum / double(cameras.size());
  if (!maps.empty()) SetDisparities(std::move(maps));
}

void CameraField::SetDisparities(std::vector<ImageF> disparities) {
  CheckInput(disparities.size() == views_.size(), "camera field: {} disparity maps for {} views",
             disparities.size(), views_.size());
  for (std::size_t i = 0; i < views_.size(); ++i)
    CheckInput(disparities[i].channels() == 1 && disparities[i].width() == width() &&
                   disparities[i].height() == height(),
               "camera field: view {} disparity map is {}x{} with {} channels, not {}x{} with 1", i,
               disparities[i].width(), disparities[i].height(), disparities[i].channels(), width(),
               height());
  min_disparity_px_ = std::numeric_limits<double>::infinity();
  max_disparity_px_ = -min_disparity_px_;
  for (std::size_t i = 0; i < views_.size(); ++i) {
    FieldView& view = views_[i];
    view.disparity = std::move(disparities[i]);
    view.disparity_bound = TileMaxMap(view.disparity);
    for (int y = 0; y < view.disparity.height(); ++y) {
      const float* row = view.disparity.row(y);
      for (int x = 0; x < view.disparity.width(); ++x) {
        if (!std::isfinite(row[x])) continue;
        min_disparity_px_ = std::min(min_disparity_px_, double(row[x]));
        max_disparity_px_ = std::max(max_disparity_px_, double(row[x]));
      }
    }
  }
  if (min_disparity_px_ > max_disparity_px_) min_disparity_px_ = max_disparity_px_ = 0;
}

raysets::CameraFieldRayset CameraField::Rayset() const {
  return raysets::CameraFieldRayset(layout_.surface, columns(), rows(),
                                    views_[0].camera.intrinsics());
}

CameraField LoadCameraField(const std::string& transforms_path,
                            const raysets::FieldFitOptions& fit) {
  const CameraSet set = ReadTransforms(transforms_path);
  const std::size_t n = set.frames.size();
  std::size_t with_maps = 0;
  for (const CameraFrame& frame : set.frames) {
    CheckInput(!frame.image_path.empty(), "{}: a camera field frame has no 'file_path'",
               transforms_path);
    with_maps += !frame.disparity_path.empty();
  }
  CheckInput(with_maps == 0 || with_maps == n,
             "{}: {} of {} frames name a disparity map; name one for every frame or none",
             transforms_path, with_maps, n);
  std::vector<ImageF> colors(n), disparities(with_maps);
  std::vector<std::string> errors(n);
  ParallelFor(0, std::int64_t(n), [&](std::int64_t i) {
    try {
      colors[i] = UnitFromU8(ReadImageRgb(set.frames[i].image_path));
      if (with_maps > 0) disparities[i] = ReadPfm(set.frames[i].disparity_path);
    } catch (const InputError& e) {
      errors[i] = e.what();
    }
  });
  for (const std::string& error : errors) CheckInput(error.empty(), "{}", error);
  std::vector<PinholeCamera> cameras;
  std::vector<std::optional<std::array<int, 2>>> grid;
  for (const CameraFrame& frame : set.frames) {
    cameras.push_back(frame.camera);
    grid.push_back(frame.grid);
  }
  try {
    return CameraField(cameras, std::move(colors), std::move(disparities), set.field, grid, fit);
  } catch (const InputError& e) {
    throw InputError(transforms_path + ": " + e.what());
  }
}

std::string WriteCameraField(const CameraField& field, const std::string& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  CheckInput(!error, "{}: cannot create folder ({})", dir, error.message());
  CameraSet set;
  set.base_dir = dir;
  set.intrinsics = field.views()[0].camera.intrinsics();
  FieldSurfaceSpec spec;
  if (const auto* cylinder = dynamic_cast<const raysets::CylindricalSurface*>(&field.surface())) {
    spec.kind = FieldSurfaceSpec::Kind::kCylinder;
    spec.axis_point = cylinder->params().axis_point;
    spec.axis_direction = cylinder->params().axis;
    spec.radius = cylinder->params().radius;
    spec.facing_inward = cylinder->params().inward;
  }
  set.field = spec;
  for (std::size_t i = 0; i < field.views().size(); ++i) {
    const FieldView& view = field.views()[i];
    CameraFrame frame;
    frame.camera = view.camera;
    frame.grid = std::array<int, 2>{view.column, view.row};
    frame.image_path = (std::filesystem::path(dir) / fmt::format("{:04d}.png", i)).string();
    WriteImage(frame.image_path, U8FromUnit(view.color));
    if (field.has_disparities()) {
      frame.disparity_path =
          (std::filesystem::path(dir) / fmt::format("{:04d}_disparity.pfm", i)).string();
      WritePfm(frame.disparity_path, view.disparity);
    }
    set.frames.push_back(frame);
  }
  const std::string path = (std::filesystem::path(dir) / "transforms.json").string();
  WriteTransforms(path, set);
  return path;
}

}  // namespace rayset::render

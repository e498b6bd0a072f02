#include "rayset/render/field_eval.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "rayset/core/error.h"
#include "rayset/core/image_metrics.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/transforms.h"
#include "rayset/core/progress.h"

namespace rayset::render {

namespace {

struct Scored {
  MethodScore score;
  ImageU8 image;
};

Scored ScoreOnce(const CameraField& field, const HeldOutView& view,
                 const FieldRenderOptions& options) {
  Scored out;
  out.score.method = options.method;
  const auto start = std::chrono::steady_clock::now();
  const FieldRendering rendering = RenderCameraField(field, view.camera, options);
  out.score.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const ImageU8 color = U8FromUnit(rendering.color);
  out.score.psnr_db = ImagePsnrDb(color, view.truth);
  out.score.ssim = ImageSsim(color, view.truth);
  if (!view.mask.empty()) out.score.psnr_mask_db = ImagePsnrDb(color, view.truth, &view.mask);
  out.score.focal_depth = options.drlf.focal_depth;
  std::int64_t no_data = 0;
  for (int y = 0; y < rendering.no_data.height(); ++y)
    for (int x = 0; x < rendering.no_data.width(); ++x) no_data += rendering.no_data.at(x, y) != 0;
  out.score.no_data_fraction = double(no_data) / (double(color.width()) * color.height());
  if (options.method == FieldMethod::kDisparitySearch) {
    ImageU8 found(rendering.holes.width(), rendering.holes.height(), 1);
    std::int64_t holes = 0;
    for (int y = 0; y < found.height(); ++y)
      for (int x = 0; x < found.width(); ++x) {
        holes += rendering.holes.at(x, y);
        found.at(x, y) = rendering.holes.at(x, y) == 0;
      }
    out.score.hole_fraction = double(holes) / (double(found.width()) * found.height());
    out.score.psnr_found_db = ImagePsnrDb(color, view.truth, &found);
    out.image = FieldDebugImage(rendering);
  } else {
    out.image = color;
  }
  return out;
}

}  // namespace

void FieldEvalOptions::Check() const {
  render.Check();
  CheckInput(drlf_focal_levels >= 1 && drlf_focal_levels <= kMaxDrlfFocalLevels,
             "DRLF focal levels {} must lie in [1, {}]", drlf_focal_levels, kMaxDrlfFocalLevels);
}

std::vector<HeldOutView> LoadHeldOutViews(const std::string& cams_path, const CameraField& field) {
  const Intrinsics fallback = field.views()[0].camera.intrinsics();
  const CameraSet set = ReadTransforms(cams_path, &fallback);
  std::vector<HeldOutView> views;
  for (std::size_t i = 0; i < set.frames.size(); ++i) {
    const CameraFrame& frame = set.frames[i];
    CheckInput(!frame.image_path.empty(), "{}: frame {} has no 'file_path' (a ground-truth image)",
               cams_path, i);
    CheckInput(frame.mask_path.empty() == set.frames[0].mask_path.empty(),
               "{}: frame {} {} a 'mask_path' but frame 0 {}", cams_path, i,
               frame.mask_path.empty() ? "has no" : "has", frame.mask_path.empty() ? "has" : "not");
    HeldOutView view{frame.camera, ReadImageRgb(frame.image_path), ImageU8()};
    if (!frame.mask_path.empty()) view.mask = ReadImageGray(frame.mask_path);
    for (const auto& [image, path] :
         {std::pair{&view.truth, frame.image_path}, std::pair{&view.mask, frame.mask_path}}) {
      if (path.empty()) continue;
      CheckInput(image->width() == frame.camera.width() && image->height() == frame.camera.height(),
                 "{}: frame {} image {} is {}x{}, its camera {}x{}", cams_path, i, path,
                 image->width(), image->height(), frame.camera.width(), frame.camera.height());
    }
    views.push_back(std::move(view));
  }
  return views;
}

FieldEvaluation EvaluateCameraField(const CameraField& field, const std::vector<HeldOutView>& views,
                                    const FieldEvalOptions& options) {
  options.Check();
  CheckInput(!views.empty(), "no held-out views to evaluate");
  FieldEvaluation out;
  out.masked = !views[0].mask.empty();
  std::vector<FieldMethod> methods;
  for (FieldMethod method : options.methods) {
    if (NeedsDisparities(method) && !field.has_disparities()) {
      out.skipped.push_back(
          fmt::format("{}: the field has no disparity maps (compute them with `rayset mvs`)",
                      ToString(method)));
      continue;
    }
    methods.push_back(method);
  }
  const DisparityRange range = ResolveDisparityRange(field, options.render);
  out.per_view.assign(views.size(), {});
  out.images.assign(views.size(), {});
  Progress progress("field eval", std::int64_t(views.size() * methods.size()));
  for (FieldMethod method : methods) {
    FieldRenderOptions render = options.render;
    render.method = method;
    std::vector<Scored> best(views.size());
    if (method == FieldMethod::kDrlf) {
      // The best-focused DRLF: the focal depth of the best mean PSNR over the views.
      double best_mean = -1;
      for (int level = 0; level < options.drlf_focal_levels; ++level) {
        const double disparity = options.drlf_focal_levels == 1
                                     ? 0.5 * (range.min_px + range.max_px)
                                     : range.min_px + (range.max_px - range.min_px) * level /
                                                          (options.drlf_focal_levels - 1);
        render.drlf.focal_depth = disparity > 0 ? field.focal_px() * field.baseline() / disparity
                                                : std::numeric_limits<double>::infinity();
        std::vector<Scored> scored;
        double mean = 0;
        for (const HeldOutView& view : views) {
          scored.push_back(ScoreOnce(field, view, render));
          mean += scored.back().score.psnr_db / double(views.size());
        }
        if (mean > best_mean) best_mean = mean, best = std::move(scored);
      }
    } else {
      for (std::size_t v = 0; v < views.size(); ++v) best[v] = ScoreOnce(field, views[v], render);
    }
    MethodScore mean;
    mean.method = method;
    std::vector<double> times;
    for (std::size_t v = 0; v < views.size(); ++v) {
      const MethodScore& s = best[v].score;
      const double n = double(views.size());
      mean.psnr_db += s.psnr_db / n;
      mean.ssim += s.ssim / n;
      mean.hole_fraction += s.hole_fraction / n;
      mean.psnr_found_db += s.psnr_found_db / n;
      mean.psnr_mask_db += s.psnr_mask_db / n;
      mean.no_data_fraction = std::max(mean.no_data_fraction, s.no_data_fraction);
      mean.focal_depth = s.focal_depth;
      times.push_back(s.seconds);
      out.per_view[v].push_back(s);
      out.images[v].push_back(std::move(best[v].image));
      progress.Advance();
    }
    std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
    mean.seconds = times[times.size() / 2];
    out.mean.push_back(mean);
  }
  return out;
}

std::string FormatFieldEvaluation(const FieldEvaluation& evaluation) {
  const bool masked = evaluation.masked;
  std::string text =
      fmt::format("{:<10} {:>9}{} {:>7} {:>9}  {}\n", "method", "PSNR dB",
                  masked ? fmt::format(" {:>9}", "mask dB") : "", "SSIM", "time s", "notes");
  for (const MethodScore& s : evaluation.mean) {
    std::string notes;
    if (s.method == FieldMethod::kDrlf)
      notes = fmt::format("best focal depth {:.4g}", s.focal_depth);
    if (s.method == FieldMethod::kDisparitySearch)
      notes = fmt::format("holes {:.2f}% (black), {:.2f} dB where found", 100 * s.hole_fraction,
                          s.psnr_found_db);
    if (s.no_data_fraction > 0)
      notes += fmt::format("{}no data in up to {:.2f}% of a view", notes.empty() ? "" : "; ",
                           100 * s.no_data_fraction);
    text += fmt::format("{:<10} {:>9.2f}{} {:>7.4f} {:>9.3f}  {}\n", ToString(s.method), s.psnr_db,
                        masked ? fmt::format(" {:>9.2f}", s.psnr_mask_db) : "", s.ssim, s.seconds,
                        notes);
  }
  for (const std::string& skipped : evaluation.skipped) text += "skipped " + skipped + "\n";
  return text;
}

ImageU8 SideBySide(const std::vector<ImageU8>& images, int gap) {
  CheckInput(!images.empty(), "no images to put side by side");
  int width = 0;
  for (const ImageU8& image : images) {
    CheckInput(image.height() == images[0].height() && image.channels() == 3,
               "side-by-side images must be RGB of one height");
    width += image.width() + gap;
  }
  ImageU8 out(width - gap, images[0].height(), 3, 0);
  int x0 = 0;
  for (const ImageU8& image : images) {
    for (int y = 0; y < image.height(); ++y)
      std::copy(image.row(y), image.row(y) + 3 * image.width(), out.row(y) + 3 * x0);
    x0 += image.width() + gap;
  }
  return out;
}

PathPosition PathPositionOf(int frame, int frames, int keys) {
  const int segments = keys - 1;
  const double t = frames > 1 ? double(frame) * segments / (frames - 1) : 0;
  const int segment = std::min(int(t), segments - 1);
  return {segment, t - segment};
}

std::vector<PinholeCamera> InterpolateCameraPath(const std::vector<PinholeCamera>& keys,
                                                 int frames) {
  CheckInput(keys.size() >= 2, "a camera path needs at least 2 keyframes, not {}", keys.size());
  CheckInput(frames >= 2, "a camera path needs at least 2 frames, not {}", frames);
  const int segments = int(keys.size()) - 1;
  auto key = [&](int i) { return keys[std::clamp(i, 0, segments)]; };
  std::vector<PinholeCamera> path;
  for (int f = 0; f < frames; ++f) {
    const auto [i, a] = PathPositionOf(f, frames, int(keys.size()));
    // Catmull-Rom through keys i and i + 1, with their neighbours as tangents.
    const Vec3 p0 = key(i - 1).center(), p1 = key(i).center(), p2 = key(i + 1).center(),
               p3 = key(i + 2).center();
    const Vec3 position =
        0.5 * ((2 * p1) + (-p0 + p2) * a + (2 * p0 - 5 * p1 + 4 * p2 - p3) * a * a +
               (-p0 + 3 * p1 - 3 * p2 + p3) * a * a * a);
    const Eigen::Quaterniond q1(key(i).world_from_cam().linear()),
        q2(key(i + 1).world_from_cam().linear());
    Isometry3 pose = Isometry3::Identity();
    pose.linear() = q1.slerp(a, q2).normalized().toRotationMatrix();
    pose.translation() = position;
    path.emplace_back(keys[0].intrinsics(), pose);
  }
  return path;
}

std::vector<PinholeCamera> FieldOrbitPath(const CameraField& field, int frames,
                                          const Intrinsics& intrinsics) {
  CheckInput(frames >= 2, "a camera path needs at least 2 frames, not {}", frames);
  const double cu = 0.5 * (field.columns() - 1), cv = 0.5 * (field.rows() - 1);
  std::vector<PinholeCamera> path;
  for (int f = 0; f < frames; ++f) {
    const double angle = 2 * std::numbers::pi * f / frames;
    const double u = cu + 0.8 * cu * std::cos(angle), v = cv + 0.8 * cv * std::sin(angle);
    Isometry3 pose = Isometry3::Identity();
    pose.linear() = field.surface().CameraRotation(u, v);
    pose.translation() = field.surface().Point(u, v);
    path.emplace_back(intrinsics, pose);
  }
  return path;
}

}  // namespace rayset::render

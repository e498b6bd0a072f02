#include "rayset/video/moved_pixels.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "rayset/core/error.h"

namespace rayset::video {

void MovedPixelOptions::Check() const {
  CheckInput(std::isfinite(color_change) && color_change >= 0,
             "the colour change {} that marks a moved pixel must be non-negative", color_change);
  CheckInput(margin_px >= 0, "the margin {} px around moved pixels must be non-negative",
             margin_px);
}

ImageU8 PixelsToRedraw(const render::CameraField& before, const render::CameraField& after,
                       const PinholeCamera& camera, const render::DisparityRange& range,
                       const MovedPixelOptions& options) {
  options.Check();
  CheckInput(before.views().size() == after.views().size() && before.width() == after.width() &&
                 before.height() == after.height(),
             "two time steps of one rig must have the same views ({} of {}x{}, {} of {}x{})",
             before.views().size(), before.width(), before.height(), after.views().size(),
             after.width(), after.height());
  cv::Mat redraw(camera.height(), camera.width(), CV_8U, cv::Scalar(0));
  // Depths along a reference ray at the ends of the range: z = f · b / d (the far end at a
  // small disparity when the range reaches 0, for the vanishing point).
  const double fb = after.focal_px() * after.baseline();
  const double near_z = fb / std::max(range.max_px, 1e-3);
  const double far_z = fb / std::max(range.min_px, 0.25);
  const float threshold = float(options.color_change);
  const int thickness = 2 * options.margin_px + 1;
  for (std::size_t v = 0; v < after.views().size(); ++v) {
    const render::FieldView& a = before.views()[v];
    const render::FieldView& b = after.views()[v];
    for (int y = 0; y < b.color.height(); ++y)
      for (int x = 0; x < b.color.width(); ++x) {
        bool changed = false;
        for (int c = 0; c < 3 && !changed; ++c)
          changed = std::abs(a.color.at(x, y, c) - b.color.at(x, y, c)) > threshold;
        if (!changed) continue;
        const Vec3 direction = b.camera.PixelDirectionCam(x + 0.5, y + 0.5);
        const Vec3 near_point = b.camera.world_from_cam() * (direction * near_z);
        const Vec3 far_point = b.camera.world_from_cam() * (direction * far_z);
        Vec2 p, q;
        if (!camera.Project(near_point, &p) || !camera.Project(far_point, &q)) {
          // A ray that passes behind the camera: redraw everything rather than guess.
          redraw.setTo(1);
          return FromMat<std::uint8_t>(redraw);
        }
        // Pixel centres at i + 0.5 (docs/conventions.md); OpenCV draws at integers.
        cv::line(redraw, cv::Point2d(p.x() - 0.5, p.y() - 0.5),
                 cv::Point2d(q.x() - 0.5, q.y() - 0.5), cv::Scalar(1), thickness, cv::LINE_8);
      }
  }
  return FromMat<std::uint8_t>(redraw);
}

double RedrawFraction(const ImageU8& redraw) {
  std::int64_t set = 0;
  for (int y = 0; y < redraw.height(); ++y)
    for (int x = 0; x < redraw.width(); ++x) set += redraw.at(x, y) != 0;
  return double(set) / (double(redraw.width()) * redraw.height());
}

}  // namespace rayset::video

#include "rayset/capture/rectified_view.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "rayset/core/error.h"

namespace rayset::capture {

Intrinsics RectifiedIntrinsics(const std::vector<Intrinsics>& cameras) {
  CheckInput(!cameras.empty(), "rectification needs at least one camera");
  Intrinsics k;
  k.width = cameras[0].width;
  k.height = cameras[0].height;
  double focal = 0;
  for (const Intrinsics& c : cameras) focal += 0.5 * (c.fx + c.fy);
  k.fx = k.fy = focal / double(cameras.size());
  k.cx = 0.5 * k.width;
  k.cy = 0.5 * k.height;
  return k;
}

RectificationMap::RectificationMap(const Intrinsics& source, const Eigen::Matrix3d& rig_from_cam,
                                   const Intrinsics& rectified)
    : source_(source), valid_(rectified.width, rectified.height, 1) {
  const PinholeCamera camera(source, Isometry3::Identity());
  const Eigen::Matrix3d cam_from_rig = rig_from_cam.transpose();
  map_float_.create(rectified.height, rectified.width, CV_32FC2);
  for (int y = 0; y < rectified.height; ++y) {
    cv::Vec2f* out = map_float_.ptr<cv::Vec2f>(y);
    for (int x = 0; x < rectified.width; ++x) {
      const Vec3 ray_rig((x + 0.5 - rectified.cx) / rectified.fx,
                         (y + 0.5 - rectified.cy) / rectified.fy, 1.0);
      const Vec3 ray_cam = cam_from_rig * ray_rig;
      bool inside = false;
      Vec2 pixel(-1e4, -1e4);
      if (ray_cam.z() > 1e-6) {
        const Vec2 d = camera.Distort(Vec2(ray_cam.x() / ray_cam.z(), ray_cam.y() / ray_cam.z()));
        pixel = Vec2(source.fx * d.x() + source.cx, source.fy * d.y() + source.cy);
        inside = pixel.x() >= 0 && pixel.y() >= 0 && pixel.x() <= source.width &&
                 pixel.y() <= source.height;
      }
      valid_.at(x, y) = inside ? 255 : 0;
      // OpenCV samples with pixel centres at integers; keep valid samples inside the centres.
      out[x] = inside ? cv::Vec2f(float(std::clamp(pixel.x() - 0.5, 0.0, source.width - 1.0)),
                                  float(std::clamp(pixel.y() - 0.5, 0.0, source.height - 1.0)))
                      : cv::Vec2f(-1e4f, -1e4f);
    }
  }
  cv::convertMaps(map_float_, cv::Mat(), map_fixed_, map_fraction_, CV_16SC2);
}

Vec2 RectificationMap::SourcePixel(int x, int y) const {
  const cv::Vec2f p = map_float_.at<cv::Vec2f>(y, x);
  return Vec2(p[0] + 0.5, p[1] + 0.5);
}

ImageU8 RectificationMap::Apply(const ImageU8& picture) const {
  CheckInput(picture.width() == source_.width && picture.height() == source_.height,
             "a {}x{} picture cannot be rectified with a map for {}x{} pictures", picture.width(),
             picture.height(), source_.width, source_.height);
  const cv::Scalar no_data = picture.channels() == 3
                                 ? cv::Scalar(kNoDataRgb[0], kNoDataRgb[1], kNoDataRgb[2])
                                 : cv::Scalar(0);
  cv::Mat out;
  cv::remap(ToMat(picture), out, map_fixed_, map_fraction_, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
            no_data);
  return FromMat<std::uint8_t>(out);
}

}  // namespace rayset::capture

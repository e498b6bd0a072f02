#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"

namespace rayset::capture {

// The colour of pixels that map outside a camera's picture (no data; green, as Fig. 6-19).
inline constexpr std::uint8_t kNoDataRgb[3] = {0, 255, 0};

// The intrinsics every rectified picture shares: the pictures' size, square pixels with the
// cameras' mean focal length, a centred principal point and no distortion.
Intrinsics RectifiedIntrinsics(const std::vector<Intrinsics>& cameras);

// Section 6.5.3 with 6.5.2's undistortion folded in: the map from the pixels of a rectified
// picture (intrinsics `rectified`, looking along the rig frame's z) to a camera's own picture
// (intrinsics `source` with their distortion, turned by `rig_from_cam`), built once per camera
// and applied to each of its pictures with one bilinear resampling.
class RectificationMap {
 public:
  RectificationMap(const Intrinsics& source, const Eigen::Matrix3d& rig_from_cam,
                   const Intrinsics& rectified);

  // The rectified picture (RGB or grey, as the input); no-data pixels are kNoDataRgb (grey: 0).
  ImageU8 Apply(const ImageU8& picture) const;
  // 255 where the rectified pixel maps inside the source picture, 0 where it is no data.
  const ImageU8& valid() const { return valid_; }
  // The source pixel (rayset's continuous coordinates) of rectified pixel centre (x, y).
  Vec2 SourcePixel(int x, int y) const;

 private:
  Intrinsics source_;
  cv::Mat map_fixed_, map_fraction_;  // cv::remap's fixed-point maps (OpenCV pixel coordinates)
  cv::Mat map_float_;
  ImageU8 valid_;
};

}  // namespace rayset::capture

#pragma once

#include <cmath>
#include <limits>

namespace rayset {

// The one place where depth and the two disparity conventions meet.
//
// Stereo disparity (Middlebury): d = x_left − x_right in pixels, for two rectified cameras with
// focal length f_px and baseline b: d = f_px · b / z, z the depth along the optical axis.
// Camera-field disparity (Eq. 6-10): δ = |Cm| / |CM| ∈ (0, 1], m the pixel on an image plane
// at distance `plane_distance` from the centre C, M the scene point; along any ray
// δ = plane_distance / z. Depth or disparity +inf means "no value".

inline double StereoDisparityFromDepth(double depth_z, double focal_px, double baseline) {
  return depth_z > 0 && std::isfinite(depth_z) ? focal_px * baseline / depth_z
                                               : std::numeric_limits<double>::infinity();
}

inline double DepthFromStereoDisparity(double disparity_px, double focal_px, double baseline) {
  return disparity_px > 0 && std::isfinite(disparity_px) ? focal_px * baseline / disparity_px
                                                         : std::numeric_limits<double>::infinity();
}

inline double FieldDisparityFromDepth(double depth_z, double plane_distance) {
  return depth_z > 0 && std::isfinite(depth_z) ? plane_distance / depth_z
                                               : std::numeric_limits<double>::infinity();
}

inline double DepthFromFieldDisparity(double delta, double plane_distance) {
  return delta > 0 && std::isfinite(delta) ? plane_distance / delta
                                           : std::numeric_limits<double>::infinity();
}

// δ from a stereo disparity of cameras `baseline` apart: both are inverse depths.
inline double FieldDisparityFromStereo(double disparity_px, double focal_px, double baseline,
                                       double plane_distance) {
  return FieldDisparityFromDepth(DepthFromStereoDisparity(disparity_px, focal_px, baseline),
                                 plane_distance);
}

}  // namespace rayset

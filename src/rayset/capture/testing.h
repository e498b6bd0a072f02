#pragma once

#include <vector>

#include <Eigen/Core>

#include "rayset/capture/rig.h"
#include "rayset/core/camera.h"
#include "rayset/core/image.h"

namespace rayset::capture::testing {

// Pinhole intrinsics with a centred principal point and square pixels.
Intrinsics CentredIntrinsics(int width, int height, double focal_px, double k1 = 0, double k2 = 0);

// A rig of cols × rows cameras `spacing_m` apart in front of the built-in scene, each turned
// by a random rotation of up to `max_angle_deg` about every axis (rig_from_cam, the truth) and
// ray traced with `intrinsics` (their distortion included): the static views.
struct RenderedRig {
  Rig rig;
  std::vector<Eigen::Matrix3d> rig_from_cam;
  std::vector<ImageU8> pictures;
};
RenderedRig RenderStaticRig(int cols, int rows, double spacing_m, const Intrinsics& intrinsics,
                            double max_angle_deg, unsigned seed);

// A rig of image sequences with known time offsets: the static views of RenderStaticRig
// (parallel cameras, no distortion) with a ball of radius `ball_radius_m` flying in front of the
// scene along a smooth closed path (rig frame, OpenCV axes: around (s, s, 2.5 m) for spacing
// s), drawn with anti-aliased edges. Camera i's picture k shows the ball at rig time
// k / fps + offset_s[i]. Writes DIR/cC_rR/NNNN.png and returns the rig (intrinsics given).
struct MovingRig {
  Rig rig;
  Intrinsics intrinsics;
  std::vector<double> offset_s;
};
MovingRig WriteMovingRig(const std::string& dir, int cols, int rows, const Intrinsics& intrinsics,
                         int num_pictures, const std::vector<double>& offset_s,
                         double ball_radius_m = 0.25);

// The largest angle (degrees) between estimated and true rotations after the one global
// rotation that best aligns them (chordal mean), which no method can know from the pictures.
double MaxRotationErrorDeg(const std::vector<Eigen::Matrix3d>& estimate,
                           const std::vector<Eigen::Matrix3d>& truth);

// How far apart, in pixels of the true focal length, the undistorted rays of the image's pixels
// (every 8th along both axes) point under an estimated and the true camera model: the RMS over
// the image of the undistortion's error.
double UndistortionRmsPx(const Intrinsics& estimate, const Intrinsics& truth);

}  // namespace rayset::capture::testing

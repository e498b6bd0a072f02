#pragma once

#include <vector>

#include <Eigen/Core>

#include "rayset/capture/rig.h"
#include "rayset/core/camera.h"
#include "rayset/core/image.h"

namespace rayset::capture {

struct MatchRotationOptions {
  // SIFT features kept per picture.
  int max_features = 4000;
  // Lowe's ratio test: the best match must be this much closer than the second best.
  double ratio = 0.8;
  // Outliers: matches farther than this from the epipolar line of a RANSAC essential matrix
  // (pixels).
  double ransac_threshold_px = 1.5;
  // A pair of neighbours counts only with at least this many inlier matches.
  int min_pair_matches = 15;
  // Huber scale of the epipolar residuals in the refinement (pixels).
  double huber_px = 1.0;
  // After a first refinement, matches still farther than this from their epipolar planes are
  // dropped (pixels) and the rotations refined again.
  double trim_px = 2.0;
  int max_iterations = 100;
  // The rotations count as not converged when the residuals' RMS stays above this (pixels).
  double max_rms_px = 2.0;

  void Check() const;
};

// Inlier matches of one pair of neighbouring cameras (indices into the rig's cameras).
struct PairMatches {
  int camera_a = 0;
  int camera_b = 0;
  int matches = 0;
};

struct RotationEstimate {
  // Per camera: its undistorted frame to the rig frame (OpenCV axes).
  std::vector<Eigen::Matrix3d> rig_from_cam;
  double rms_px = 0;  // the epipolar residuals' RMS at the end (kept matches, pixels)
  int iterations = 0;
  std::vector<PairMatches> pairs;
};

// Section 6.5.3 for any scene: the rotations that make every camera's image plane parallel to
// the plane of the centres, from SIFT matches between each camera and its 8 grid neighbours.
// The centres are known (the grid and its spacing fix the baseline t between two cameras in
// the rig frame), so a match's rays R_a d_a and R_b d_b must lie in one plane with t:
// t · (R_a d_a × R_b d_b) = 0. All rotations are refined together by Gauss-Newton on these
// epipolar residuals (Huber-weighted, in pixels), from the identity (cameras roughly parallel),
// after RANSAC removes the outliers of each pair, and again without the matches the first
// refinement leaves more than trim_px away; the cameras' mean rotation is held at the identity.
// `pictures` are the cameras' static views (MedianPicture), `intrinsics` their calibrations. Throws
// InputError when a camera has no neighbour it shares `min_pair_matches` matches with, or when the
// refinement does not converge below `max_rms_px`.
RotationEstimate RotationsFromMatches(const Rig& rig, const std::vector<ImageU8>& pictures,
                                      const std::vector<Intrinsics>& intrinsics,
                                      const MatchRotationOptions& options);

}  // namespace rayset::capture

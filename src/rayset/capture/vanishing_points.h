#pragma once

#include <vector>

#include <Eigen/Core>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"

namespace rayset::capture {

struct VanishingPointOptions {
  // Canny's hysteresis thresholds on the grey picture.
  double canny_low = 40;
  double canny_high = 120;
  // Straight runs of edge pixels shorter than this are dropped (pixels).
  double min_segment_px = 20;
  // A segment belongs to a vanishing point when its interpretation plane passes within this
  // angle of the point's direction (degrees).
  double inlier_angle_deg = 1.0;
  // A family needs at least this many segments.
  int min_family_segments = 10;
  // The two families' vanishing directions must be at least this far apart (degrees).
  double min_family_angle_deg = 30;
  // RANSAC hypotheses (pairs of segments) per family.
  int ransac_iterations = 2000;
  // Families tried per camera before the rig's two are chosen.
  int candidate_families = 4;
  // Two cameras' vanishing points agree within this angle (degrees).
  double agreement_deg = 5;

  void Check() const;
};

// Two vanishing points of one picture on the Gaussian sphere (section 6.5.3).
struct VanishingPoints {
  bool found = false;
  // Unit directions in the camera's undistorted frame (OpenCV axes); `depth` is the family's
  // nearer the optical axis (the thesis's V0, the new z axis), `across` the other (V1).
  Vec3 depth = Vec3::UnitZ();
  Vec3 across = Vec3::UnitX();
  int depth_segments = 0;
  int across_segments = 0;
};

// A line segment of a picture as a great circle on the Gaussian sphere: the unit normal of its
// interpretation plane (through the camera centre) in the camera's undistorted frame, and its
// weight (the edge pixels it was fitted to).
struct LineSegment {
  Vec3 normal;
  double weight = 0;
};
struct LineSegments {
  std::vector<LineSegment> segments;
};

// Section 6.5.3's edges and lines: Canny edges of the undistorted picture (the thesis used the
// Sobel response), straight runs of edge pixels (probabilistic Hough, bridging the gaps Canny
// leaves at a checker's corners), each refitted to its edge pixels by total least squares.
LineSegments FindLineSegments(const ImageU8& picture, const Intrinsics& intrinsics,
                              const VanishingPointOptions& options);

// Section 6.5.3's two families of parallel lines and their vanishing points, for every camera
// of a rig: in each camera the strongest families (RANSAC on pairs of segments: the point
// whose great circles carry the most weight), then the two directions that the most cameras
// found (nearly parallel cameras see one family at nearly one direction), refitted in each
// camera by least squares on the Gaussian sphere (the v minimising Σ w (n · v)² over the
// family's segments). `found` is false for a camera without both families.
std::vector<VanishingPoints> FindRigVanishingPoints(const std::vector<LineSegments>& cameras,
                                                    const VanishingPointOptions& options);

// The thesis's rotation of one camera: z toward V0, x in the plane of C, V0 and V1, so that
// after rotation every camera looks along the scene's own directions. Returns scene_from_cam.
Eigen::Matrix3d SceneFromCamera(const VanishingPoints& points);

// Rig rotations from each camera's scene_from_cam: the scene's axes are fixed but their
// rotation to the rig frame is not known from vanishing points; it is taken as the rotation
// that turns the cameras' mean orientation to the identity (the rig's cameras face roughly
// along its normal), rig_from_cam_i = G · scene_from_cam_i with G the rotation nearest
// Σ scene_from_cam_iᵀ.
std::vector<Eigen::Matrix3d> RigFromSceneRotations(
    const std::vector<Eigen::Matrix3d>& scene_from_cam);

// The rotation nearest `m` in the Frobenius norm (its polar factor, det +1).
Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& m);

}  // namespace rayset::capture

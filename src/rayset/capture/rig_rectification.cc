#include "rayset/capture/rig_rectification.h"

#include <fmt/format.h>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"

namespace rayset::capture {

RectifyMethod ParseRectifyMethod(const std::string& name) {
  if (name == "vanishing") return RectifyMethod::kVanishing;
  if (name == "matches") return RectifyMethod::kMatches;
  CheckInput(name == "auto", "--rectify: '{}' is not one of vanishing, matches, auto", name);
  return RectifyMethod::kAuto;
}

RigRectificationResult RectifyRig(const Rig& rig, const std::vector<ImageU8>& static_views,
                                  const std::vector<Intrinsics>& intrinsics, RectifyMethod method,
                                  const VanishingPointOptions& vanishing,
                                  const MatchRotationOptions& matches) {
  RigRectificationResult result;
  if (method != RectifyMethod::kVanishing) {
    try {
      const RotationEstimate estimate =
          RotationsFromMatches(rig, static_views, intrinsics, matches);
      int count = 0;
      for (const PairMatches& p : estimate.pairs) count += p.matches;
      result.report.push_back(fmt::format(
          "{}feature matches: {} in {} pairs of neighbours, epipolar RMS {:.3f} px after {} "
          "iterations",
          method == RectifyMethod::kAuto ? "auto: " : "", count, estimate.pairs.size(),
          estimate.rms_px, estimate.iterations));
      result.rectification = {estimate.rig_from_cam, "matches"};
      return result;
    } catch (const InputError& e) {
      if (method == RectifyMethod::kMatches) throw;
      result.report.push_back(
          fmt::format("auto: no rotations from matches ({}): vanishing points", e.what()));
    }
  }
  const int n = int(rig.cameras.size());
  std::vector<LineSegments> segments(n);
  ParallelFor(0, n, [&](std::int64_t i) {
    segments[i] = FindLineSegments(static_views[i], intrinsics[i], vanishing);
  });
  const std::vector<VanishingPoints> points = FindRigVanishingPoints(segments, vanishing);
  std::vector<Eigen::Matrix3d> scene_from_cam;
  for (int i = 0; i < n; ++i) {
    CheckInput(points[i].found,
               "{}: {} shows no two families of parallel lines ({} segments at least each); try "
               "--rectify matches",
               rig.path, rig.cameras[i].Name(), vanishing.min_family_segments);
    scene_from_cam.push_back(SceneFromCamera(points[i]));
    result.report.push_back(fmt::format("{}: vanishing points from {} and {} line segments",
                                        rig.cameras[i].Name(), points[i].depth_segments,
                                        points[i].across_segments));
  }
  result.rectification = {RigFromSceneRotations(scene_from_cam), "vanishing"};
  return result;
}

}  // namespace rayset::capture

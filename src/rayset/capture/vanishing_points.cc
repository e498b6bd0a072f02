#include "rayset/capture/vanishing_points.h"

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <opencv2/imgproc.hpp>

#include "rayset/capture/rectified_view.h"
#include "rayset/core/error.h"

namespace rayset::capture {
namespace {

using Segment = LineSegment;

// The v minimising Σ w (n · v)² over the inliers: the least eigenvector of Σ w n nᵀ.
Vec3 FitPoint(const std::vector<Segment>& segments, const std::vector<int>& members) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (int i : members)
    m += segments[i].weight * segments[i].normal * segments[i].normal.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(m);
  return solver.eigenvectors().col(0);
}

std::vector<int> Inliers(const std::vector<Segment>& segments, const std::vector<int>& pool,
                         const Vec3& v, double sin_threshold, double* weight) {
  std::vector<int> inliers;
  *weight = 0;
  for (int i : pool)
    if (std::abs(segments[i].normal.dot(v)) < sin_threshold) {
      inliers.push_back(i);
      *weight += segments[i].weight;
    }
  return inliers;
}

// The family of segments with the most length through one point, among `pool`; a point
// within min_family_angle_deg of one in `avoid` is not taken.
std::vector<int> BestFamily(const std::vector<Segment>& segments, const std::vector<int>& pool,
                            const VanishingPointOptions& options, const std::vector<Vec3>& avoid,
                            Vec3* point, std::mt19937* rng) {
  if (pool.size() < 2) return {};
  const double sin_threshold = std::sin(options.inlier_angle_deg * M_PI / 180);
  const double cos_min = std::cos(options.min_family_angle_deg * M_PI / 180);
  std::uniform_int_distribution<int> pick(0, int(pool.size()) - 1);
  double best_weight = 0;
  std::vector<int> best;
  for (int it = 0; it < options.ransac_iterations; ++it) {
    const int a = pool[pick(*rng)], b = pool[pick(*rng)];
    if (a == b) continue;
    const Vec3 cross = segments[a].normal.cross(segments[b].normal);
    if (cross.norm() < 1e-6) continue;
    const Vec3 v = cross.normalized();
    bool near = false;
    for (const Vec3& a2 : avoid) near |= std::abs(v.dot(a2)) > cos_min;
    if (near) continue;
    double weight = 0;
    std::vector<int> inliers = Inliers(segments, pool, v, sin_threshold, &weight);
    if (weight > best_weight) {
      best_weight = weight;
      best = std::move(inliers);
      *point = v;
    }
  }
  // Least squares on the inliers, then the inliers of the refined point, twice.
  for (int round = 0; round < 2 && best.size() >= 2; ++round) {
    *point = FitPoint(segments, best);
    double weight = 0;
    best = Inliers(segments, pool, *point, sin_threshold, &weight);
  }
  return best;
}

// A camera's strongest families, greedily: the best family, then the best of the rest away
// from it, and so on; their vanishing directions.
std::vector<Vec3> CandidateDirections(const std::vector<Segment>& segments,
                                      const VanishingPointOptions& options, std::mt19937* rng) {
  std::vector<Vec3> candidates;
  std::vector<int> pool(segments.size());
  for (std::size_t i = 0; i < pool.size(); ++i) pool[i] = int(i);
  for (int f = 0; f < options.candidate_families; ++f) {
    Vec3 point;
    const std::vector<int> family = BestFamily(segments, pool, options, candidates, &point, rng);
    if (int(family.size()) < options.min_family_segments) break;
    candidates.push_back(point);
    std::vector<char> taken(segments.size(), 0);
    for (int i : family) taken[i] = 1;
    std::erase_if(pool, [&](int i) { return taken[i] != 0; });
  }
  return candidates;
}

// The rig's cameras are nearly parallel, so one family of scene lines has nearly one vanishing
// direction in every camera's frame: the two directions found by the most cameras (a box's
// stripes in one view, a shadow's edge in another, do not win). Fewer than two when the cameras
// agree on fewer.
std::vector<Vec3> RigDirections(const std::vector<std::vector<Vec3>>& candidates,
                                const VanishingPointOptions& options) {
  const double cos_agree = std::cos(options.agreement_deg * M_PI / 180);
  const double cos_min = std::cos(options.min_family_angle_deg * M_PI / 180);
  const auto support = [&](const Vec3& v) {
    int cameras_agreeing = 0;
    for (const std::vector<Vec3>& camera : candidates) {
      bool agrees = false;
      for (const Vec3& w : camera) agrees |= std::abs(v.dot(w)) > cos_agree;
      cameras_agreeing += agrees;
    }
    return cameras_agreeing;
  };
  std::vector<Vec3> rig_points;
  for (int k = 0; k < 2; ++k) {
    int best_support = 0;
    Vec3 best = Vec3::Zero();
    for (const std::vector<Vec3>& camera : candidates)
      for (const Vec3& v : camera) {
        bool near = false;
        for (const Vec3& p : rig_points) near |= std::abs(v.dot(p)) > cos_min;
        const int s = near ? 0 : support(v);
        if (s > best_support) {
          best_support = s;
          best = v;
        }
      }
    if (best_support == 0) break;
    rig_points.push_back(best);
  }
  return rig_points;
}

// The camera's two vanishing points, refined from the rig's two directions (V0 the one nearer
// the optical axis) with the camera's own segments.
VanishingPoints RefineInCamera(const std::vector<Segment>& segments,
                               const std::vector<Vec3>& candidates,
                               const std::array<Vec3, 2>& rig_points,
                               const VanishingPointOptions& options) {
  const double cos_agree = std::cos(options.agreement_deg * M_PI / 180);
  const double sin_threshold = std::sin(options.inlier_angle_deg * M_PI / 180);
  std::vector<int> all(segments.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = int(i);
  Vec3 refined[2];
  int counts[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    // Start from this camera's own candidate nearest the rig's direction, if it has one.
    Vec3 start = rig_points[k];
    for (const Vec3& w : candidates)
      if (std::abs(w.dot(rig_points[k])) > cos_agree) start = w;
    double weight = 0;
    std::vector<int> members = Inliers(segments, all, start, sin_threshold, &weight);
    for (int round = 0; round < 3 && members.size() >= 2; ++round) {
      start = FitPoint(segments, members);
      members = Inliers(segments, all, start, sin_threshold, &weight);
    }
    refined[k] = start;
    counts[k] = int(members.size());
  }
  VanishingPoints v;
  v.found = counts[0] >= options.min_family_segments && counts[1] >= options.min_family_segments;
  v.depth = refined[0].z() < 0 ? -refined[0] : refined[0];
  v.across = refined[1].x() < 0 ? -refined[1] : refined[1];
  v.depth_segments = counts[0];
  v.across_segments = counts[1];
  return v;
}

}  // namespace

Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& m) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

void VanishingPointOptions::Check() const {
  CheckInput(min_segment_px > 0 && inlier_angle_deg > 0 && min_family_angle_deg > 0 &&
                 min_family_angle_deg < 90,
             "vanishing point thresholds out of range");
  CheckInput(min_family_segments >= 2, "min_family_segments is {}, it must be >= 2",
             min_family_segments);
  CheckInput(ransac_iterations >= 1, "ransac_iterations is {}, it must be >= 1", ransac_iterations);
  CheckInput(candidate_families >= 2, "candidate_families is {}, it must be >= 2",
             candidate_families);
  CheckInput(agreement_deg > 0, "agreement_deg is {}, it must be > 0", agreement_deg);
}

LineSegments FindLineSegments(const ImageU8& picture, const Intrinsics& intrinsics,
                              const VanishingPointOptions& options) {
  options.Check();
  // Lines are straight only without distortion: detect them in the undistorted picture.
  Intrinsics undistorted = intrinsics;
  undistorted.k1 = undistorted.k2 = undistorted.p1 = undistorted.p2 = 0;
  const RectificationMap map(intrinsics, Eigen::Matrix3d::Identity(), undistorted);
  const ImageU8 straight = map.Apply(picture);
  cv::Mat gray;
  if (straight.channels() == 3)
    cv::cvtColor(ToMat(straight), gray, cv::COLOR_RGB2GRAY);
  else
    gray = ToMat(straight).clone();
  // Edges (Canny), straight runs of edge pixels (probabilistic Hough), and each run's line
  // fitted to its edge pixels by total least squares: a checker's edges flip contrast at every
  // square, so gradient-based segment detectors break them where edge chains do not.
  cv::Mat edges;
  cv::Canny(gray, edges, options.canny_low, options.canny_high, 3, true);
  // The border of the no-data region is an edge of the map, not of the scene.
  cv::Mat no_data;
  cv::erode(ToMat(map.valid()), no_data, cv::Mat(), cv::Point(-1, -1), 3);
  edges.setTo(0, no_data == 0);
  std::vector<cv::Vec4i> runs;
  // Gaps of a few pixels are bridged: Canny breaks the checker's lines at every corner.
  cv::HoughLinesP(edges, runs, 1, CV_PI / 360, int(options.min_segment_px * 0.75),
                  options.min_segment_px, 6);
  LineSegments found;
  for (const cv::Vec4i& run : runs) {
    const Eigen::Vector2d p(run[0] + 0.5, run[1] + 0.5), q(run[2] + 0.5, run[3] + 0.5);
    const Eigen::Vector2d along = (q - p).normalized(), across(-along.y(), along.x());
    // The edge pixels within 1.5 px of the run, between its ends.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    std::vector<Eigen::Vector2d> members;
    const int x0 = std::max(0, std::min(run[0], run[2]) - 2),
              x1 = std::min(edges.cols - 1, std::max(run[0], run[2]) + 2);
    const int y0 = std::max(0, std::min(run[1], run[3]) - 2),
              y1 = std::min(edges.rows - 1, std::max(run[1], run[3]) + 2);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        if (!edges.at<std::uint8_t>(y, x)) continue;
        const Eigen::Vector2d e(x + 0.5, y + 0.5);
        const double t = (e - p).dot(along);
        if (std::abs((e - p).dot(across)) > 1.5 || t < 0 || t > (q - p).norm()) continue;
        members.push_back(e);
        mean += e;
      }
    if (members.size() < 8) continue;
    mean /= double(members.size());
    for (const Eigen::Vector2d& e : members) scatter += (e - mean) * (e - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> fit(scatter);
    const Eigen::Vector2d direction = fit.eigenvectors().col(1);
    double lo = 1e300, hi = -1e300;
    for (const Eigen::Vector2d& e : members) {
      lo = std::min(lo, (e - mean).dot(direction));
      hi = std::max(hi, (e - mean).dot(direction));
    }
    const Eigen::Vector2d a2 = mean + lo * direction, b2 = mean + hi * direction;
    const Vec3 a((a2.x() - undistorted.cx) / undistorted.fx,
                 (a2.y() - undistorted.cy) / undistorted.fy, 1);
    const Vec3 b((b2.x() - undistorted.cx) / undistorted.fx,
                 (b2.y() - undistorted.cy) / undistorted.fy, 1);
    found.segments.push_back({a.cross(b).normalized(), double(members.size())});
  }
  return found;
}

std::vector<VanishingPoints> FindRigVanishingPoints(const std::vector<LineSegments>& cameras,
                                                    const VanishingPointOptions& options) {
  options.Check();
  const int n = int(cameras.size());
  std::mt19937 rng(12345);
  std::vector<std::vector<Vec3>> candidates(n);
  for (int c = 0; c < n; ++c)
    candidates[c] = CandidateDirections(cameras[c].segments, options, &rng);
  const std::vector<Vec3> rig = RigDirections(candidates, options);
  std::vector<VanishingPoints> out(n);
  if (rig.size() < 2) return out;
  std::array<Vec3, 2> rig_points = {rig[0], rig[1]};
  // V0 is the direction nearer the optical axis.
  if (std::abs(rig_points[1].z()) > std::abs(rig_points[0].z()))
    std::swap(rig_points[0], rig_points[1]);
  for (int c = 0; c < n; ++c)
    out[c] = RefineInCamera(cameras[c].segments, candidates[c], rig_points, options);
  return out;
}

Eigen::Matrix3d SceneFromCamera(const VanishingPoints& points) {
  const Vec3 z = points.depth.normalized();
  const Vec3 x = (points.across - points.across.dot(z) * z).normalized();
  const Vec3 y = z.cross(x);
  Eigen::Matrix3d scene_from_cam;
  scene_from_cam.row(0) = x.transpose();
  scene_from_cam.row(1) = y.transpose();
  scene_from_cam.row(2) = z.transpose();
  return scene_from_cam;
}

std::vector<Eigen::Matrix3d> RigFromSceneRotations(
    const std::vector<Eigen::Matrix3d>& scene_from_cam) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const Eigen::Matrix3d& r : scene_from_cam) sum += r.transpose();
  const Eigen::Matrix3d rig_from_scene = NearestRotation(sum);
  std::vector<Eigen::Matrix3d> out;
  for (const Eigen::Matrix3d& r : scene_from_cam) out.push_back(rig_from_scene * r);
  return out;
}

}  // namespace rayset::capture

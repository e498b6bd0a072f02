#include "rayset/capture/rotations_from_matches.h"

#include <cmath>

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "rayset/capture/normal_equations.h"
#include "rayset/core/error.h"
#include "rayset/core/parallel.h"

namespace rayset::capture {
namespace {

struct CameraFeatures {
  std::vector<Vec3> rays;  // undistorted camera-frame directions, unit length
  cv::Mat descriptors;
};

CameraFeatures DetectFeatures(const ImageU8& picture, const Intrinsics& intrinsics,
                              const MatchRotationOptions& options) {
  cv::Mat gray;
  const cv::Mat image = ToMat(picture);
  if (picture.channels() == 3)
    cv::cvtColor(image, gray, cv::COLOR_RGB2GRAY);
  else
    gray = image;
  std::vector<cv::KeyPoint> keypoints;
  CameraFeatures features;
  cv::SIFT::create(options.max_features)
      ->detectAndCompute(gray, cv::noArray(), keypoints, features.descriptors);
  const PinholeCamera camera(intrinsics, Isometry3::Identity());
  for (const cv::KeyPoint& k : keypoints)
    features.rays.push_back(camera.PixelDirectionCam(k.pt.x + 0.5, k.pt.y + 0.5).normalized());
  return features;
}

// Mutual best matches that pass the ratio test.
std::vector<std::array<int, 2>> MatchFeatures(const CameraFeatures& a, const CameraFeatures& b,
                                              double ratio) {
  if (a.descriptors.rows < 2 || b.descriptors.rows < 2) return {};
  cv::BFMatcher matcher(cv::NORM_L2);
  std::vector<std::vector<cv::DMatch>> ab, ba;
  matcher.knnMatch(a.descriptors, b.descriptors, ab, 2);
  matcher.knnMatch(b.descriptors, a.descriptors, ba, 2);
  std::vector<int> best_of_b(b.descriptors.rows, -1);
  for (const auto& m : ba)
    if (m.size() == 2 && m[0].distance < ratio * m[1].distance)
      best_of_b[m[0].queryIdx] = m[0].trainIdx;
  std::vector<std::array<int, 2>> matches;
  for (const auto& m : ab)
    if (m.size() == 2 && m[0].distance < ratio * m[1].distance &&
        best_of_b[m[0].trainIdx] == m[0].queryIdx)
      matches.push_back({m[0].queryIdx, m[0].trainIdx});
  return matches;
}

// A match between two cameras as their unit rays, and the unit baseline from a to b in the
// rig frame.
struct EpipolarPair {
  int a = 0, b = 0;
  Vec3 baseline_rig;
  std::vector<Vec3> rays_a, rays_b;
};

// The sine of the angle between ray_b and the epipolar plane spanned by the baseline and
// ray_a: 0 for a consistent match.
double EpipolarResidual(const Vec3& baseline, const Vec3& ray_a, const Vec3& ray_b) {
  const Vec3 normal = baseline.cross(ray_a);
  return normal.dot(ray_b) / std::max(normal.norm(), 1e-12);
}

Eigen::Matrix3d Exp(const Vec3& omega) {
  const double angle = omega.norm();
  if (angle < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix();
}

Vec3 Log(const Eigen::Matrix3d& rotation) {
  const Eigen::AngleAxisd aa(rotation);
  return aa.angle() * aa.axis();
}

struct Refinement {
  bool converged = false;
  int iterations = 0;
  double rms_px = 0;
};

// The Huber-weighted epipolar residuals of every pair in pixels, with the prior holding the
// cameras' mean rotation at the identity.
class EpipolarCost {
 public:
  EpipolarCost(const std::vector<EpipolarPair>& pairs, double focal, int cameras, double huber_px)
      : pairs_(pairs), focal_(focal), n_(cameras), huber_px_(huber_px) {
    for (const EpipolarPair& p : pairs) residuals_ += int(p.rays_a.size());
    prior_weight_ = double(residuals_) * focal * focal;
  }

  // The cost of rotations `r`; `rms` (if given) gets the RMS residual without the prior.
  double Cost(const std::vector<Eigen::Matrix3d>& r, double* rms) const {
    double cost = 0, squares = 0;
    for (const EpipolarPair& p : pairs_)
      for (std::size_t m = 0; m < p.rays_a.size(); ++m) {
        const double e =
            focal_ * EpipolarResidual(p.baseline_rig, r[p.a] * p.rays_a[m], r[p.b] * p.rays_b[m]);
        const double abs_e = std::abs(e);
        cost += abs_e <= huber_px_ ? 0.5 * e * e : huber_px_ * (abs_e - 0.5 * huber_px_);
        squares += e * e;
      }
    cost += 0.5 * prior_weight_ * MeanLog(r).squaredNorm();
    if (rms) *rms = std::sqrt(squares / std::max(residuals_, 1));
    return cost;
  }

  // The Gauss-Newton normal equations h ω = −g in the rotation increments ω_i (R_i <- exp(ω_i)
  // R_i), the Huber weights as in iteratively reweighted least squares.
  void Linearise(const std::vector<Eigen::Matrix3d>& rotations, Eigen::MatrixXd* h_out,
                 Eigen::VectorXd* g_out) const {
    Eigen::MatrixXd& h = *h_out;
    Eigen::VectorXd& g = *g_out;
    h = Eigen::MatrixXd::Zero(3 * n_, 3 * n_);
    g = Eigen::VectorXd::Zero(3 * n_);
    const double eps = 1e-7;
    for (const EpipolarPair& p : pairs_)
      for (std::size_t m = 0; m < p.rays_a.size(); ++m) {
        const Vec3 ra = rotations[p.a] * p.rays_a[m];
        const Vec3 rb = rotations[p.b] * p.rays_b[m];
        const double e = focal_ * EpipolarResidual(p.baseline_rig, ra, rb);
        Eigen::Vector3d ja, jb;
        for (int k = 0; k < 3; ++k) {
          const Vec3 dw = Vec3::Unit(k) * eps;
          ja(k) = (focal_ * EpipolarResidual(p.baseline_rig, ra + dw.cross(ra), rb) - e) / eps;
          jb(k) = (focal_ * EpipolarResidual(p.baseline_rig, ra, rb + dw.cross(rb)) - e) / eps;
        }
        const double w = std::abs(e) <= huber_px_ ? 1.0 : huber_px_ / std::abs(e);
        const int ia = 3 * p.a, ib = 3 * p.b;
        h.block<3, 3>(ia, ia) += w * ja * ja.transpose();
        h.block<3, 3>(ib, ib) += w * jb * jb.transpose();
        h.block<3, 3>(ia, ib) += w * ja * jb.transpose();
        h.block<3, 3>(ib, ia) += w * jb * ja.transpose();
        g.segment<3>(ia) += w * e * ja;
        g.segment<3>(ib) += w * e * jb;
      }
    // The prior's residual sqrt(weight) · mean_i log(R_i); d/dω_i = I / n.
    const Vec3 mean = MeanLog(rotations);
    for (int i = 0; i < n_; ++i) {
      g.segment<3>(3 * i) += prior_weight_ * mean / n_;
      for (int j = 0; j < n_; ++j)
        h.block<3, 3>(3 * i, 3 * j) +=
            prior_weight_ / (double(n_) * n_) * Eigen::Matrix3d::Identity();
    }
  }

 private:
  Vec3 MeanLog(const std::vector<Eigen::Matrix3d>& r) const {
    Vec3 mean = Vec3::Zero();
    for (const Eigen::Matrix3d& m : r) mean += Log(m) / n_;
    return mean;
  }

  const std::vector<EpipolarPair>& pairs_;
  const double focal_;
  const int n_;
  const double huber_px_;
  int residuals_ = 0;
  double prior_weight_ = 0;
};

// Levenberg-Marquardt on all rotations together, R_i <- exp(ω_i) R_i, on Huber-weighted
// epipolar residuals in pixels. The residuals fix the cameras' relative rotations well but
// their common rotation only weakly (tilting every baseline toward the view shows only through
// parallax), so a prior holds the cameras' mean rotation at the identity: the one global
// rotation the pictures cannot be trusted with.
Refinement RefineRotations(const std::vector<EpipolarPair>& pairs, double focal,
                           const MatchRotationOptions& options,
                           std::vector<Eigen::Matrix3d>* rotations_io) {
  std::vector<Eigen::Matrix3d>& rotations = *rotations_io;
  const int n = int(rotations.size());
  const EpipolarCost problem(pairs, focal, n, options.huber_px);
  Refinement result;
  double cost = problem.Cost(rotations, nullptr);
  double damping = 1e-3;
  for (; result.iterations < options.max_iterations && !result.converged; ++result.iterations) {
    Eigen::MatrixXd h;
    Eigen::VectorXd g;
    problem.Linearise(rotations, &h, &g);
    bool stepped = false;
    for (int attempt = 0; attempt < 20 && !stepped; ++attempt) {
      Eigen::MatrixXd damped = h;
      damped.diagonal() *= 1 + damping;
      const Eigen::VectorXd step = SolveNormalEquations(damped, -g);
      std::vector<Eigen::Matrix3d> trial = rotations;
      for (int i = 0; i < n; ++i) trial[i] = Exp(step.segment<3>(3 * i)) * rotations[i];
      const double trial_cost = problem.Cost(trial, nullptr);
      if (trial_cost <= cost) {
        result.converged = step.cwiseAbs().maxCoeff() < 1e-9 || cost - trial_cost <= 1e-10 * cost;
        rotations = trial;
        cost = trial_cost;
        damping = std::max(damping / 10, 1e-9);
        stepped = true;
      } else {
        damping *= 10;
      }
    }
    if (!stepped) result.converged = true;  // no step lowers the cost: a minimum
  }
  problem.Cost(rotations, &result.rms_px);
  return result;
}

// Every pair of grid neighbours (8-neighbourhood), a < b, with its baseline; no matches yet.
std::vector<EpipolarPair> NeighbourPairs(const Rig& rig) {
  const int n = int(rig.cameras.size());
  std::vector<EpipolarPair> pairs;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const int dc = rig.cameras[b].grid[0] - rig.cameras[a].grid[0];
      const int dr = rig.cameras[b].grid[1] - rig.cameras[a].grid[1];
      if (std::abs(dc) > 1 || std::abs(dr) > 1) continue;
      EpipolarPair pair;
      pair.a = a;
      pair.b = b;
      // The rig frame in OpenCV axes: x along increasing column, y along increasing row.
      pair.baseline_rig = Vec3(dc * rig.spacing_m[0], dr * rig.spacing_m[1], 0).normalized();
      pairs.push_back(pair);
    }
  return pairs;
}

// The pair's matches that RANSAC keeps as inliers of an essential matrix, as rays.
void MatchPair(const std::vector<CameraFeatures>& features, double focal,
               const MatchRotationOptions& options, EpipolarPair* pair) {
  const CameraFeatures &fa = features[pair->a], &fb = features[pair->b];
  const auto matches = MatchFeatures(fa, fb, options.ratio);
  if (int(matches.size()) < options.min_pair_matches) return;
  std::vector<cv::Point2d> na, nb;
  for (const auto& [ia, ib] : matches) {
    const Vec3 &ra = fa.rays[ia], &rb = fb.rays[ib];
    na.emplace_back(ra.x() / ra.z(), ra.y() / ra.z());
    nb.emplace_back(rb.x() / rb.z(), rb.y() / rb.z());
  }
  cv::Mat inliers;
  cv::findEssentialMat(na, nb, 1.0, cv::Point2d(0, 0), cv::RANSAC, 0.999,
                       options.ransac_threshold_px / focal, inliers);
  if (inliers.empty()) return;
  for (std::size_t m = 0; m < matches.size(); ++m)
    if (inliers.at<std::uint8_t>(int(m))) {
      pair->rays_a.push_back(fa.rays[matches[m][0]]);
      pair->rays_b.push_back(fb.rays[matches[m][1]]);
    }
}

// Drops the matches `rotations` leave farther than `trim_px` from their epipolar planes, and
// the pairs left without any.
void TrimMatches(const std::vector<Eigen::Matrix3d>& rotations, double focal, double trim_px,
                 std::vector<EpipolarPair>* pairs) {
  for (EpipolarPair& p : *pairs) {
    EpipolarPair kept = p;
    kept.rays_a.clear();
    kept.rays_b.clear();
    for (std::size_t m = 0; m < p.rays_a.size(); ++m)
      if (focal * std::abs(EpipolarResidual(p.baseline_rig, rotations[p.a] * p.rays_a[m],
                                            rotations[p.b] * p.rays_b[m])) <=
          trim_px) {
        kept.rays_a.push_back(p.rays_a[m]);
        kept.rays_b.push_back(p.rays_b[m]);
      }
    p = std::move(kept);
  }
  std::erase_if(*pairs, [&](const EpipolarPair& p) { return p.rays_a.empty(); });
}

}  // namespace

void MatchRotationOptions::Check() const {
  CheckInput(max_features >= 50, "max_features is {}, it must be >= 50", max_features);
  CheckInput(ratio > 0 && ratio < 1, "the ratio test's ratio is {}, it must lie in (0, 1)", ratio);
  CheckInput(ransac_threshold_px > 0 && huber_px > 0 && trim_px > 0 && max_rms_px > 0,
             "the match thresholds must be > 0");
  CheckInput(min_pair_matches >= 8, "min_pair_matches is {}, it must be >= 8", min_pair_matches);
  CheckInput(max_iterations >= 1, "max_iterations is {}, it must be >= 1", max_iterations);
}

RotationEstimate RotationsFromMatches(const Rig& rig, const std::vector<ImageU8>& pictures,
                                      const std::vector<Intrinsics>& intrinsics,
                                      const MatchRotationOptions& options) {
  options.Check();
  const int n = int(rig.cameras.size());
  std::vector<CameraFeatures> features(n);
  ParallelFor(0, n, [&](std::int64_t i) {
    features[i] = DetectFeatures(pictures[i], intrinsics[i], options);
  });
  double focal = 0;
  for (const Intrinsics& k : intrinsics) focal += 0.5 * (k.fx + k.fy) / n;

  // Every pair of grid neighbours, its matches and RANSAC inliers.
  std::vector<EpipolarPair> pairs = NeighbourPairs(rig);
  ParallelFor(0, std::int64_t(pairs.size()),
              [&](std::int64_t p) { MatchPair(features, focal, options, &pairs[p]); });
  std::erase_if(pairs, [&](const EpipolarPair& p) {
    return int(p.rays_a.size()) < options.min_pair_matches;
  });
  RotationEstimate estimate;
  std::vector<int> pairs_of_camera(n, 0);
  for (const EpipolarPair& p : pairs) {
    ++pairs_of_camera[p.a];
    ++pairs_of_camera[p.b];
    estimate.pairs.push_back({p.a, p.b, int(p.rays_a.size())});
  }
  for (int i = 0; i < n; ++i)
    CheckInput(pairs_of_camera[i] > 0,
               "{}: {} shares fewer than {} feature matches with each of its neighbours; the "
               "rotations cannot be found from matches (try --rectify vanishing)",
               rig.path, rig.cameras[i].Name(), options.min_pair_matches);

  // Refine with every RANSAC inlier, drop the matches the refined rotations still leave
  // farther than trim_px from their epipolar planes (repeated texture, highlights), refine again.
  std::vector<Eigen::Matrix3d> rotations(n, Eigen::Matrix3d::Identity());
  Refinement refinement = RefineRotations(pairs, focal, options, &rotations);
  TrimMatches(rotations, focal, options.trim_px, &pairs);
  const int first_iterations = refinement.iterations;
  refinement = RefineRotations(pairs, focal, options, &rotations);
  estimate.iterations = first_iterations + refinement.iterations;
  estimate.rms_px = refinement.rms_px;
  CheckInput(refinement.converged && estimate.rms_px <= options.max_rms_px,
             "{}: the rotations from matches did not converge (epipolar RMS {:.3g} px after {} "
             "iterations, at most {:.3g} px allowed); try --rectify vanishing",
             rig.path, estimate.rms_px, estimate.iterations, options.max_rms_px);
  estimate.rig_from_cam = rotations;
  return estimate;
}

}  // namespace rayset::capture

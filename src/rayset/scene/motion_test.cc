#include "rayset/scene/motion.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::scene {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

Mat3 AxisAngle(double angle_rad, const Vec3& axis) {
  return Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
}

TEST(MotionTest, KeyTimesGiveTheKeysExactly) {
  const Motion motion({{-1, Vec3(0.5, 0, 0), Vec3(0, 0, 2), 10 * kDeg},
                       {0.5, Vec3(0, 1, 0), Vec3(1, 1, 0), -40 * kDeg},
                       {2, Vec3(0, 0, 3), Vec3(0, 1, 0), 200 * kDeg}});
  for (const MotionKey& key : motion.keys()) {
    const Isometry3 pose = motion.At(key.time_s);
    EXPECT_LT((pose.translation() - key.translation_m).norm(), 1e-15);
    EXPECT_LT((pose.linear() - AxisAngle(key.angle_rad, key.axis)).norm(), 1e-15);
  }
}

TEST(MotionTest, HoldsTheEndKeysOutsideTheirTimes) {
  const Motion motion(
      {{0, Vec3(1, 2, 3), Vec3::UnitZ(), 0.3}, {1, Vec3::Zero(), Vec3::UnitZ(), 0}});
  EXPECT_LT((motion.At(-5).translation() - Vec3(1, 2, 3)).norm(), 1e-15);
  EXPECT_LT((motion.At(-5).linear() - AxisAngle(0.3, Vec3::UnitZ())).norm(), 1e-15);
  EXPECT_LT(motion.At(7).translation().norm(), 1e-15);
  EXPECT_TRUE(Motion().At(3).isApprox(Isometry3::Identity()));
}

TEST(MotionTest, SameAxisInterpolatesTheAngleLinearlyBeyondHalfATurn) {
  // 0° to 300° about y between t = 1 and t = 3: at t = 2.5 the angle is 225°, the translation
  // three quarters of the way (the shortest arc would turn the other way).
  const Motion motion(
      {{1, Vec3(0, 0, 0), Vec3::UnitY(), 0}, {3, Vec3(4, -2, 1), Vec3::UnitY(), 300 * kDeg}});
  const Isometry3 pose = motion.At(2.5);
  EXPECT_LT((pose.translation() - Vec3(3, -1.5, 0.75)).norm(), 1e-14);
  EXPECT_LT((pose.linear() - AxisAngle(225 * kDeg, Vec3::UnitY())).norm(), 1e-14);
}

TEST(MotionTest, DifferentAxesFollowTheShortestArc) {
  // R(s) = R_a · Rot(s · θ, u) with θ, u the angle and axis of R_aᵀ R_b.
  const MotionKey a{0, Vec3::Zero(), Vec3(0, 0, 1), 30 * kDeg};
  const MotionKey b{2, Vec3::Zero(), Vec3(1, 0, 1), 70 * kDeg};
  const Motion motion({a, b});
  const Mat3 ra = AxisAngle(a.angle_rad, a.axis), rb = AxisAngle(b.angle_rad, b.axis);
  const Eigen::AngleAxisd relative(Mat3(ra.transpose() * rb));
  for (const double s : {0.1, 0.5, 0.8}) {
    const Mat3 expected = ra * AxisAngle(s * relative.angle(), relative.axis());
    EXPECT_LT((motion.At(2 * s).linear() - expected).norm(), 1e-12) << s;
  }
}

TEST(MotionTest, BadKeysAreNamed) {
  try {
    Motion({{0, Vec3::Zero(), Vec3::UnitZ(), 0}, {0, Vec3::Zero(), Vec3::UnitZ(), 0}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "motion key 1: time 0 s must be later than the previous key's 0 s");
  }
  EXPECT_THROW(Motion(std::vector<MotionKey>{}), InputError);
  EXPECT_THROW(Motion({{0, Vec3::Zero(), Vec3::Zero(), 1}}), InputError);
}

}  // namespace
}  // namespace rayset::scene

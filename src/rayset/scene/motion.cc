#include "rayset/scene/motion.h"

#include <algorithm>
#include <cmath>

#include "rayset/core/error.h"

namespace rayset::scene {
namespace {

Mat3 KeyRotation(const MotionKey& key) {
  return Eigen::AngleAxisd(key.angle_rad, key.axis).toRotationMatrix();
}

Isometry3 KeyPose(const MotionKey& key) {
  Isometry3 pose = Isometry3::Identity();
  pose.linear() = KeyRotation(key);
  pose.translation() = key.translation_m;
  return pose;
}

}  // namespace

Motion::Motion(std::vector<MotionKey> keys) : keys_(std::move(keys)) {
  CheckInput(!keys_.empty(), "a motion needs at least one key");
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    MotionKey& key = keys_[i];
    CheckInput(std::isfinite(key.time_s), "motion key {}: time {} must be finite", i, key.time_s);
    CheckInput(i == 0 || key.time_s > keys_[i - 1].time_s,
               "motion key {}: time {} s must be later than the previous key's {} s", i, key.time_s,
               i == 0 ? 0.0 : keys_[i - 1].time_s);
    CheckInput(key.translation_m.allFinite() && std::isfinite(key.angle_rad),
               "motion key {}: translation and angle must be finite", i);
    CheckInput(key.axis.allFinite() && key.axis.norm() > 0,
               "motion key {}: the rotation axis must be a non-zero vector", i);
    key.axis.normalize();
  }
}

Isometry3 Motion::At(double time_s) const {
  if (keys_.empty()) return Isometry3::Identity();
  if (time_s <= keys_.front().time_s) return KeyPose(keys_.front());
  if (time_s >= keys_.back().time_s) return KeyPose(keys_.back());
  const auto after =
      std::upper_bound(keys_.begin(), keys_.end(), time_s,
                       [](double t, const MotionKey& key) { return t < key.time_s; });
  const MotionKey& a = *(after - 1);
  const MotionKey& b = *after;
  const double s = (time_s - a.time_s) / (b.time_s - a.time_s);
  Isometry3 pose = Isometry3::Identity();
  pose.translation() = (1 - s) * a.translation_m + s * b.translation_m;
  if (a.axis.isApprox(b.axis, 1e-12)) {
    pose.linear() =
        Eigen::AngleAxisd((1 - s) * a.angle_rad + s * b.angle_rad, a.axis).toRotationMatrix();
  } else {
    const Eigen::Quaterniond qa(KeyRotation(a)), qb(KeyRotation(b));
    pose.linear() = qa.slerp(s, qb).toRotationMatrix();
  }
  return pose;
}

}  // namespace rayset::scene

#pragma once

#include <vector>

#include "rayset/core/camera.h"

namespace rayset::scene {

// One key of an object's motion: at `time_s` the object is turned by `angle_rad` about `axis`
// (through its anchor, see Scene::SetMotion) and then moved by `translation_m`.
struct MotionKey {
  double time_s = 0;
  Vec3 translation_m = Vec3::Zero();
  // Any non-zero vector; normalised by Motion.
  Vec3 axis = Vec3::UnitZ();
  double angle_rad = 0;
};

// Keyframed rigid motion, time in seconds. Before the first key the object holds the first
// key's pose, after the last key the last one's. Between keys a and b, at s = (t − t_a) /
// (t_b − t_a):
//   translation (1 − s) T_a + s T_b;
//   rotation R_a · exp(s · log(R_aᵀ R_b)): when a and b share their axis that is the angle
//   (1 − s) θ_a + s θ_b about it, so one axis may spin by more than half a turn between keys;
//   otherwise the shortest arc from R_a to R_b (spherical linear interpolation).
class Motion {
 public:
  Motion() = default;
  // Throws InputError for no keys, times that are not finite and strictly increasing, or a
  // non-finite translation, angle or zero axis (naming the key).
  explicit Motion(std::vector<MotionKey> keys);

  const std::vector<MotionKey>& keys() const { return keys_; }
  bool empty() const { return keys_.empty(); }
  // The displacement at time t: x ↦ R(t) x + T(t), the rotation about the origin of the
  // object's anchor frame (see Scene::SetMotion). The identity for an empty motion.
  Isometry3 At(double time_s) const;

 private:
  std::vector<MotionKey> keys_;
};

}  // namespace rayset::scene

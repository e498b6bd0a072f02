#include "rayset/video/space_time_path.h"

#include <algorithm>
#include <cmath>

#include "rayset/core/error.h"
#include "rayset/core/io/transforms.h"
#include "rayset/render/field_eval.h"

namespace rayset::video {

std::vector<SpaceTimeView> ReadSpaceTimeViews(const std::string& path, const Intrinsics& intrinsics,
                                              std::vector<std::string>* files_read) {
  const CameraSet set = ReadTransforms(path, &intrinsics);
  CheckInput(!set.frames.empty(), "{}: no frames", path);
  std::vector<SpaceTimeView> views;
  for (std::size_t i = 0; i < set.frames.size(); ++i) {
    const CameraFrame& frame = set.frames[i];
    CheckInput(frame.time_s.has_value(),
               "{}: frame {} has no 'time' (seconds on the rig clock): every wanted view of a "
               "dynamic scene needs one",
               path, i);
    views.push_back({frame.camera, *frame.time_s});
    if (files_read && !frame.image_path.empty()) files_read->push_back(frame.image_path);
  }
  return views;
}

std::vector<SpaceTimeView> InterpolateSpaceTimePath(const std::vector<SpaceTimeView>& keys,
                                                    int frames) {
  CheckInput(keys.size() >= 2, "a path needs at least 2 keyframes, not {}", keys.size());
  std::vector<PinholeCamera> key_cameras;
  for (const SpaceTimeView& key : keys) {
    CheckInput(key.camera.width() == keys[0].camera.width() &&
                   key.camera.height() == keys[0].camera.height(),
               "the keyframes of a path must share one image size ({}x{}, not {}x{})",
               keys[0].camera.width(), keys[0].camera.height(), key.camera.width(),
               key.camera.height());
    key_cameras.push_back(key.camera);
  }
  const std::vector<PinholeCamera> poses = render::InterpolateCameraPath(key_cameras, frames);

  const int segments = int(keys.size()) - 1;
  std::vector<SpaceTimeView> path;
  for (int f = 0; f < frames; ++f) {
    const render::PathPosition at = render::PathPositionOf(f, frames, int(keys.size()));
    const Intrinsics& k0 = keys[at.segment].camera.intrinsics();
    const Intrinsics& k1 = keys[std::min(at.segment + 1, segments)].camera.intrinsics();
    const auto mix = [&](double a, double b) { return a + (b - a) * at.fraction; };
    Intrinsics intrinsics = k0;
    intrinsics.fx = mix(k0.fx, k1.fx);
    intrinsics.fy = mix(k0.fy, k1.fy);
    intrinsics.cx = mix(k0.cx, k1.cx);
    intrinsics.cy = mix(k0.cy, k1.cy);
    const double time_s =
        mix(keys[at.segment].time_s, keys[std::min(at.segment + 1, segments)].time_s);
    path.push_back({PinholeCamera(intrinsics, poses[f].world_from_cam()), time_s});
  }
  return path;
}

}  // namespace rayset::video

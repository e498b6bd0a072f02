#pragma once

#include <string>
#include <vector>

#include "rayset/core/camera.h"

namespace rayset::video {

// A wanted view of a dynamic scene: a camera in the rig frame and the instant it shows, in
// seconds on the rig clock (docs/rig.md, docs/novel_video.md).
struct SpaceTimeView {
  PinholeCamera camera;
  double time_s = 0;
};

// The wanted views of a CAMS.json (a transforms.json, intrinsics defaulting to `intrinsics`)
// whose every frame has a `time` key. The files the cameras name are appended to `files_read`
// when it is given, so that no output replaces one. Throws InputError naming the file and the
// first frame without a time.
std::vector<SpaceTimeView> ReadSpaceTimeViews(const std::string& path, const Intrinsics& intrinsics,
                                              std::vector<std::string>* files_read = nullptr);

// A path in space and time through keyframes spread evenly over `frames` views: positions on a
// Catmull-Rom spline and orientations by spherical interpolation (as render's camera paths),
// focal lengths and times linearly between neighbouring keys. Two keys at one time stop the
// clock while the camera moves (bullet time); falling times run it backwards. Throws InputError
// for fewer than 2 keys or frames, or keys of different image sizes.
std::vector<SpaceTimeView> InterpolateSpaceTimePath(const std::vector<SpaceTimeView>& keys,
                                                    int frames);

}  // namespace rayset::video

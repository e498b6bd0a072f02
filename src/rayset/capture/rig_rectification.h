#pragma once

#include <string>
#include <vector>

#include "rayset/capture/rig.h"
#include "rayset/capture/rig_files.h"
#include "rayset/capture/rotations_from_matches.h"
#include "rayset/capture/vanishing_points.h"
#include "rayset/core/image.h"

namespace rayset::capture {

// How section 6.5.3's rotations are found: the thesis's vanishing points, feature matches
// between neighbours, or automatically: matches, and vanishing points where the matches give no
// rotations. (On the built-in scene matches hold every camera within 0.11°, the vanishing
// points within 1.9-7°; docs/capture.md.)
enum class RectifyMethod { kVanishing, kMatches, kAuto };
// "vanishing", "matches" or "auto"; throws InputError naming the value otherwise.
RectifyMethod ParseRectifyMethod(const std::string& name);

struct RigRectificationResult {
  RigRectification rectification;
  // What was done, one line each (the method, and why auto chose it; per-method statistics).
  std::vector<std::string> report;
};

// The rotations of every camera from its static view (MedianPicture) and calibration. Throws
// InputError when the method chosen cannot find them (no two families of lines in some camera,
// too few matches, no convergence).
RigRectificationResult RectifyRig(const Rig& rig, const std::vector<ImageU8>& static_views,
                                  const std::vector<Intrinsics>& intrinsics, RectifyMethod method,
                                  const VanishingPointOptions& vanishing,
                                  const MatchRotationOptions& matches);

}  // namespace rayset::capture

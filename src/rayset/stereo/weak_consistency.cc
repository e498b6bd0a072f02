#include "rayset/stereo/weak_consistency.h"

#include <cmath>

#include "rayset/core/error.h"

namespace rayset::stereo {
namespace {

void CheckMaps(const std::vector<ImageF>& maps, const ViewWarps& warps) {
  CheckInput(int(maps.size()) == warps.num_views(), "{} disparity maps for {} views", maps.size(),
             warps.num_views());
  for (std::size_t s = 0; s < maps.size(); ++s)
    CheckInput(maps[s].width() == warps.width() && maps[s].height() == warps.height() &&
                   maps[s].channels() == 1,
               "disparity map {} is {}x{}x{}, the views {}x{}x1", s, maps[s].width(),
               maps[s].height(), maps[s].channels(), warps.width(), warps.height());
}

// Calls violates(t, q, d) for every value d at p of every view s and every other view t with
// q = w^{s,t}(p, d); counts the calls that return true.
template <typename Violates>
std::int64_t CountViolations(const std::vector<ImageF>& maps, const ViewWarps& warps,
                             const Violates& violates) {
  CheckMaps(maps, warps);
  std::int64_t violations = 0;
  for (int s = 0; s < warps.num_views(); ++s)
    for (int y = 0; y < warps.height(); ++y)
      for (int x = 0; x < warps.width(); ++x) {
        const float value = maps[s].at(x, y);
        if (!std::isfinite(value)) continue;
        const int d = int(std::lround(value));
        for (int t = 0; t < warps.num_views(); ++t)
          if (t != s) violations += violates(t, warps.Warp(s, t, x, y, d), d);
      }
  return violations;
}

bool HasValue(const ImageF& map, const PixelIndex& q) { return std::isfinite(map.at(q[0], q[1])); }

}  // namespace

std::int64_t CountStrongViolations(const std::vector<ImageF>& maps, const ViewWarps& warps) {
  return CountViolations(maps, warps, [&](int t, const PixelIndex& q, int d) {
    return !warps.Inside(q) || !HasValue(maps[t], q) || std::lround(maps[t].at(q[0], q[1])) != d;
  });
}

std::int64_t CountWeakViolations(const std::vector<ImageF>& maps, const ViewWarps& warps) {
  return CountViolations(maps, warps, [&](int t, const PixelIndex& q, int d) {
    if (!warps.Inside(q)) return false;
    return !HasValue(maps[t], q) || std::lround(maps[t].at(q[0], q[1])) < d;
  });
}

}  // namespace rayset::stereo

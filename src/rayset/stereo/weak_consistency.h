#pragma once

#include <cstdint>
#include <vector>

#include "rayset/core/image.h"
#include "rayset/stereo/view_warps.h"

namespace rayset::stereo {

// The consistency constraints of §5.1.2 on the disparity maps of views that share an image
// plane. `maps[s]` is view s's disparity map in pixels (+inf where no value, i.e. outside G_s);
// values are warped and compared at integer precision (rounded to the nearest integer), the
// precision of the warps. Each function returns the number of violating pairs (p, t): a pixel p
// with a value in view s and another view t for which the constraint fails.

// Strong consistency (Eq. 5-1): p ∈ G_s ⇒ ∀t: q ∈ G_t ∧ d^s(p) = d^t(q), q = w^{s,t}(p, d^s(p)).
// A q outside view t's image counts as a violation (q ∉ G_t).
std::int64_t CountStrongViolations(const std::vector<ImageF>& maps, const ViewWarps& warps);

// Weak consistency (Eq. 5-2): p ∈ G_s ⇒ ∀t: (q ∈ F_t ⇒ q ∈ G_t ∧ d^s(p) ≤ d^t(q)): the point of
// every value is either visible or occluded by a nearer one in every view that sees its
// direction.
std::int64_t CountWeakViolations(const std::vector<ImageF>& maps, const ViewWarps& warps);

}  // namespace rayset::stereo

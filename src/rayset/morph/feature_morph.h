#pragma once

#include <vector>

#include "rayset/core/image.h"
#include "rayset/morph/field_warp.h"
#include "rayset/morph/morph_regions.h"

namespace rayset::morph {

// Every control segment of the regions at t: the outline and hole edges and the extra features
// of all regions, in layer and region order.
std::vector<Segment2> AllControlSegments(const MorphRegions& regions, double t);

// The feature-based morph baseline (4.3.5): one Beier–Neely warp over the whole image with all
// segments of all regions as features, then (1 − t) A(W_0(h)) + t B(W_1(h)). Throws InputError
// when the images differ in size or t lies outside [0, 1].
ImageU8 FeatureMorph(const ImageU8& a, const ImageU8& b, const MorphRegions& regions, double t,
                     const FieldWarpOptions& options = {});

}  // namespace rayset::morph

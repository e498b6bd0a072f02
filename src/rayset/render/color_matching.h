#pragma once

#include "rayset/render/field_rays.h"

namespace rayset::render {

// Colour-matching interpolation (6.2, Fig. 6-3): with no depth at all, the point of the ray
// whose projections into the four references agree best in colour.
//
// The references are stepped together along their epipolar segments b_u m_u from the near end
// of `range` to its far end, in steps of the common inverse distance E = 1/CM (Eq. 6-7) small
// enough that the fastest-moving reference advances at most one pixel per step: the order in
// which Fig. 6-3 advances "the image u that has the highest value of E[u]". At each step the
// colours (bilinear) are averaged with the weights of Eq. 6-4 and their dissimilarity is the
// weighted sum of Euclidean RGB distances from that mean; the mean of the least dissimilar step
// is the colour (Eq. 6-5). Returns false when no step has every weighted reference in view.
bool ColorMatchRay(const FieldRay& ray, const DisparityRange& range, float* rgb);

}  // namespace rayset::render

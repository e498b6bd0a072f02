#pragma once

#include <string>
#include <vector>

#include "rayset/core/image.h"
#include "rayset/morph/layer_morph.h"

namespace rayset::morph {

// One method's in-between frame against the true view.
struct MorphMethodResult {
  // "layer", "feature" or "dissolve".
  std::string method;
  ImageU8 image;
  // PSNR over the whole frame, and over the mask of pixels that show what one reference does
  // not (NaN when the mask is empty).
  double psnr_db = 0;
  double psnr_one_view_only_db = 0;
};

// The comparison of 4.3.5 at t: the layer-based morph (`morph`, built from `a` and `b`), the
// feature-based morph with the same regions and the cross-dissolve, each against `truth`, with
// `one_view_only` (1 channel, non-zero where the truth shows a surface A or B does not see).
std::vector<MorphMethodResult> EvaluateMorphMethods(const LayerMorph& morph, const ImageU8& a,
                                                    const ImageU8& b, double t,
                                                    const ImageU8& truth,
                                                    const ImageU8& one_view_only);

}  // namespace rayset::morph

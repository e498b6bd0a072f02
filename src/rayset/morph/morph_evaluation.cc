#include "rayset/morph/morph_evaluation.h"

#include <algorithm>
#include <limits>

#include "rayset/core/image_metrics.h"
#include "rayset/morph/cross_dissolve.h"
#include "rayset/morph/feature_morph.h"

namespace rayset::morph {
namespace {

bool AnyNonZero(const ImageU8& mask) {
  for (int y = 0; y < mask.height(); ++y)
    if (std::any_of(mask.row(y), mask.row(y) + mask.width(), [](std::uint8_t v) { return v; }))
      return true;
  return false;
}

}  // namespace

std::vector<MorphMethodResult> EvaluateMorphMethods(const LayerMorph& morph, const ImageU8& a,
                                                    const ImageU8& b, double t,
                                                    const ImageU8& truth,
                                                    const ImageU8& one_view_only) {
  std::vector<MorphMethodResult> results = {{"layer", morph.Render(t)},
                                            {"feature", FeatureMorph(a, b, morph.regions(), t)},
                                            {"dissolve", CrossDissolve(a, b, t)}};
  const bool has_mask = AnyNonZero(one_view_only);
  for (MorphMethodResult& result : results) {
    result.psnr_db = ImagePsnrDb(result.image, truth);
    result.psnr_one_view_only_db = has_mask ? ImagePsnrDb(result.image, truth, &one_view_only)
                                            : std::numeric_limits<double>::quiet_NaN();
  }
  return results;
}

}  // namespace rayset::morph

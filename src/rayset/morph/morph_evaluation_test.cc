// Evaluation against truth (issue 8): on a scene with a visibility change between the views,
// the layer-based morph must beat the feature-based morph by >= 2 dB PSNR and the cross-dissolve
// by >= 6 dB against the true in-between view, and show no ghosting where the background is
// visible in one view only.
#include "rayset/morph/morph_evaluation.h"

#include <gtest/gtest.h>

#include "rayset/morph/morph_synthetic_scene.h"

namespace rayset::morph {
namespace {

TEST(MorphEvaluationTest, LayerBasedBeatsFeatureBasedAndCrossDissolve) {
  const MorphSyntheticScene scene = MakeSlidingBoxScene();
  const LayerMorph morph(scene.a, scene.b, scene.regions);
  for (double t : {0.5, 0.3}) {
    const std::vector<MorphMethodResult> results = EvaluateMorphMethods(
        morph, scene.a, scene.b, t, scene.RenderAt(t), scene.OneViewOnlyMask(t));
    const MorphMethodResult &layer = results[0], &feature = results[1], &dissolve = results[2];
    EXPECT_GE(layer.psnr_db, feature.psnr_db + 2) << "t = " << t;
    EXPECT_GE(layer.psnr_db, dissolve.psnr_db + 6) << "t = " << t;
    // Ghosting: where the background shows in one view only, the layer-based morph uses the
    // recovered background while the others blend in the box.
    EXPECT_GE(layer.psnr_one_view_only_db, feature.psnr_one_view_only_db + 6) << "t = " << t;
    EXPECT_GE(layer.psnr_one_view_only_db, dissolve.psnr_one_view_only_db + 6) << "t = " << t;
    EXPECT_GE(layer.psnr_one_view_only_db, 30.0) << "t = " << t;
  }
}

}  // namespace
}  // namespace rayset::morph

// Evaluation against truth (issue 8): on a scene with a visibility change between the views,
// the layer-based morph must beat the feature-based morph by >= 2 dB PSNR and the cross-dissolve
// by >= 6 dB against the true in-between view, and show no ghosting where the background is
// visible in one view only.
#include <gtest/gtest.h>

#include "rayset/render/morph/cross_dissolve.h"
#include "rayset/render/morph/feature_morph.h"
#include "rayset/render/morph/layer_morph.h"
#include "rayset/render/morph/morph_synthetic_scene.h"

namespace rayset {
namespace {

TEST(MorphEvaluationTest, LayerBasedBeatsFeatureBasedAndCrossDissolve) {
  const MorphSyntheticScene scene = MakeSlidingBoxScene();
  const LayerMorph morph(scene.a, scene.b, scene.regions);
  for (double t : {0.5, 0.3}) {
    const ImageU8 truth = scene.RenderAt(t);
    const ImageU8 one_view = scene.OneViewOnlyMask(t);
    const ImageU8 layer = morph.Render(t);
    const ImageU8 feature = FeatureMorph(scene.a, scene.b, scene.regions, t);
    const ImageU8 dissolve = CrossDissolve(scene.a, scene.b, t);
    const double psnr_layer = MaskedPsnrDb(layer, truth),
                 psnr_feature = MaskedPsnrDb(feature, truth),
                 psnr_dissolve = MaskedPsnrDb(dissolve, truth);
    EXPECT_GE(psnr_layer, psnr_feature + 2) << "t = " << t;
    EXPECT_GE(psnr_layer, psnr_dissolve + 6) << "t = " << t;
    // Ghosting: where the background shows in one view only, the layer-based morph uses the
    // recovered background while the others blend in the box.
    const double one_view_layer = MaskedPsnrDb(layer, truth, &one_view);
    EXPECT_GE(one_view_layer, MaskedPsnrDb(feature, truth, &one_view) + 6) << "t = " << t;
    EXPECT_GE(one_view_layer, MaskedPsnrDb(dissolve, truth, &one_view) + 6) << "t = " << t;
    EXPECT_GE(one_view_layer, 30.0) << "t = " << t;
  }
}

}  // namespace
}  // namespace rayset

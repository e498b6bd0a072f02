#include "rayset/render/morph/layer_morph.h"

#include <gtest/gtest.h>

#include "rayset/render/morph/morph_image_metrics.h"
#include "rayset/render/morph/morph_synthetic_scene.h"

namespace rayset {
namespace {

TEST(LayerMorphTest, EndpointsReproduceTheReferences) {
  const MorphSyntheticScene scene = MakeSlidingBoxScene();
  const LayerMorph morph(scene.a, scene.b, scene.regions);
  EXPECT_GT(MaskedPsnrDb(morph.Render(0), scene.a), 40.0);
  EXPECT_GT(MaskedPsnrDb(morph.Render(1), scene.b), 40.0);
}

TEST(LayerMorphTest, InBetweenFrameMatchesTheTruthAtSeveralT) {
  const MorphSyntheticScene scene = MakeSlidingBoxScene();
  const LayerMorph morph(scene.a, scene.b, scene.regions);
  for (double t : {0.25, 0.5, 0.75})
    EXPECT_GT(MaskedPsnrDb(morph.Render(t), scene.RenderAt(t)), 28.0) << "t = " << t;
}

TEST(LayerMorphTest, RegionsOfTheInBetweenFrameFollowPriorities) {
  const MorphSyntheticScene scene = MakeSlidingBoxScene();
  const LayerMorph morph(scene.a, scene.b, scene.regions);
  const ImageI32 labels = morph.RegionsAt(0.5);
  // The box at t = 0.5 spans x ∈ [65, 117.8), y ∈ [27, 93).
  EXPECT_EQ(labels.at(66, 30), 0);
  EXPECT_EQ(labels.at(117, 92), 0);
  EXPECT_EQ(labels.at(64, 30), 1);
  EXPECT_EQ(labels.at(118, 50), 1);
  EXPECT_EQ(labels.at(66, 26), 1);
}

TEST(LayerMorphTest, RejectsBadInput) {
  const MorphSyntheticScene scene = MakeSlidingBoxScene();
  EXPECT_THROW(LayerMorph(scene.a, ImageU8(10, 10, 3), scene.regions), InputError);
  const LayerMorph morph(scene.a, scene.b, scene.regions);
  EXPECT_THROW(morph.Render(-0.5), InputError);
  EXPECT_THROW(morph.Render(2), InputError);
}

}  // namespace
}  // namespace rayset

#include "rayset/morph/feature_morph.h"

#include <gtest/gtest.h>

#include "rayset/core/image_metrics.h"
#include "rayset/morph/morph_synthetic_scene.h"

namespace rayset::morph {
namespace {

// Without the box, the scene is a translating background: the one region's segments move
// rigidly, so the feature-based morph is exact away from the image border (where the shift
// brings in content neither view has).
TEST(FeatureMorphTest, RigidMotionIsReproduced) {
  SlidingBoxSceneOptions options;
  options.box_a = options.box_b = Eigen::Vector4d(-30, -30, -20, -20);
  MorphSyntheticScene scene = MakeSlidingBoxScene(options);
  scene.regions.layers.erase(scene.regions.layers.begin());  // no box region
  ImageU8 interior(options.width, options.height, 1);
  for (int y = 0; y < options.height; ++y)
    for (int x = 12; x < options.width - 12; ++x) interior.at(x, y) = 255;
  for (double t : {0.25, 0.5}) {
    const ImageU8 morph = FeatureMorph(scene.a, scene.b, scene.regions, t);
    EXPECT_GT(ImagePsnrDb(morph, scene.RenderAt(t), &interior), 30.0) << "t = " << t;
  }
}

TEST(FeatureMorphTest, UsesEverySegmentOfEveryRegion) {
  const MorphSyntheticScene scene = MakeSlidingBoxScene();
  EXPECT_EQ(AllControlSegments(scene.regions, 0.5).size(), 8u);
  EXPECT_EQ(AllControlSegments(scene.regions, 1)[0].p, Point2(100, 24));
}

TEST(FeatureMorphTest, RejectsBadInput) {
  const MorphSyntheticScene scene = MakeSlidingBoxScene();
  EXPECT_THROW(FeatureMorph(scene.a, scene.b, scene.regions, 1.01), InputError);
  EXPECT_THROW(FeatureMorph(scene.a, ImageU8(5, 5, 3), scene.regions, 0.5), InputError);
}

}  // namespace
}  // namespace rayset::morph

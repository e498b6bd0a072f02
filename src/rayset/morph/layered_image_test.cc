#include "rayset/morph/layered_image.h"

#include <gtest/gtest.h>

#include "rayset/core/image_metrics.h"
#include "rayset/morph/morph_synthetic_scene.h"

namespace rayset::morph {
namespace {

TEST(LayeredImageTest, VisibleAreaIsTheLayerMinusTheLayersInFrontEq417) {
  const MorphSyntheticScene scene = MakeSlidingBoxScene();
  const int w = scene.options.width, h = scene.options.height;
  for (MorphSide side : {MorphSide::kA, MorphSide::kB}) {
    const std::vector<ImageF> visible = VisibleAreas(scene.regions, side, w, h);
    ASSERT_EQ(visible.size(), 2u);
    const Eigen::Vector4d box = side == MorphSide::kA ? scene.options.box_a : scene.options.box_b;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const double cx = x + 0.5, cy = y + 0.5;
        const bool in_box = cx >= box[0] && cx < box[2] && cy >= box[1] && cy < box[3];
        EXPECT_EQ(visible[0].at(x, y), in_box ? 1.f : 0.f);
        EXPECT_EQ(visible[1].at(x, y), in_box ? 0.f : 1.f);
      }
    }
  }
}

TEST(LayeredImageTest, ErosionLowersConfidenceNearTheBoundaryOnlyEq418) {
  ImageF visible(30, 20, 1, 0.f);
  for (int y = 5; y < 15; ++y)
    for (int x = 5; x < 25; ++x) visible.at(x, y) = 1.f;
  const ImageF support = ErodeSupport(visible, 1.0);
  EXPECT_EQ(support.at(4, 10), 0.f);           // outside stays 0
  EXPECT_NEAR(support.at(15, 10), 1.f, 1e-4);  // far inside stays 1
  EXPECT_GT(support.at(5, 10), 0.4f);          // on the boundary: about half the kernel
  EXPECT_LT(support.at(5, 10), 0.8f);
  EXPECT_EQ(ErodeSupport(visible, 0).at(5, 10), 1.f);
}

// The background hidden by the box in A: recovered from B (fill from both) it matches the true
// background; recovered from A alone (the fit) it is a smooth guess.
TEST(LayeredImageTest, BottomLayerTakesWhatItLacksFromTheOtherReference) {
  MorphSyntheticScene scene = MakeSlidingBoxScene();
  SlidingBoxSceneOptions empty = scene.options;
  empty.box_a = empty.box_b = Eigen::Vector4d(-30, -30, -20, -20);  // out of the frame
  const ImageU8 true_background = MakeSlidingBoxScene(empty).a;
  ImageU8 hidden_mask(scene.options.width, scene.options.height, 1);
  const Eigen::Vector4d& box = scene.options.box_a;
  // Pixels well inside the box, away from the antialiased border.
  for (int y = int(box[1]) + 2; y < int(box[3]) - 2; ++y)
    for (int x = int(box[0]) + 2; x < int(box[2]) - 2; ++x) hidden_mask.at(x, y) = 255;

  const ImageF a = UnitFloatFromU8(scene.a), b = UnitFloatFromU8(scene.b);
  const LayeredImagePair both = BuildLayeredImages(a, b, scene.regions);
  const double psnr_both =
      ImagePsnrDb(U8FromUnitFloat(both.a.layers[1]), true_background, &hidden_mask);
  scene.regions.layers[1].fill_from_both = false;
  const LayeredImagePair alone = BuildLayeredImages(a, b, scene.regions);
  const double psnr_alone =
      ImagePsnrDb(U8FromUnitFloat(alone.a.layers[1]), true_background, &hidden_mask);
  EXPECT_GT(psnr_both, 35.0);
  EXPECT_GT(psnr_both, psnr_alone + 10);
  // The front layer is fully visible: its image inside the box is the reference itself.
  EXPECT_GT(ImagePsnrDb(U8FromUnitFloat(both.a.layers[0]), scene.a, &hidden_mask), 50.0);
}

TEST(LayeredImageTest, RejectsImagesOfDifferentSizes) {
  const MorphSyntheticScene scene = MakeSlidingBoxScene();
  EXPECT_THROW(BuildLayeredImages(ImageF(10, 10, 3), ImageF(10, 11, 3), scene.regions), InputError);
}

}  // namespace
}  // namespace rayset::morph

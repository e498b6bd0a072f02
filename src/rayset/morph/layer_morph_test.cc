#include "rayset/morph/layer_morph.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "rayset/core/image_metrics.h"
#include "rayset/morph/morph_synthetic_scene.h"

namespace rayset::morph {
namespace {

// A striped square of side 40 turning by `angle_rad` about the centre of a 96 x 96 image, over a
// smooth background; 4 x 4 samples per pixel.
constexpr double kSquareSide = 40;
const Point2 kCentre(48, 48);

ImageU8 RenderTurningSquare(double angle_rad) {
  const Eigen::Rotation2Dd square_from_image(-angle_rad);
  ImageU8 image(96, 96, 3);
  for (int y = 0; y < 96; ++y) {
    for (int x = 0; x < 96; ++x) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int s = 0; s < 16; ++s) {
        const Point2 p(x + (s % 4 + 0.5) / 4, y + (s / 4 + 0.5) / 4);
        const Point2 q = square_from_image * (p - kCentre) / kSquareSide + Point2(0.5, 0.5);
        if (q.x() >= 0 && q.x() < 1 && q.y() >= 0 && q.y() < 1)
          sum += int(std::floor(q.x() * 5)) % 2 == 0 ? Eigen::Vector3d(0.9, 0.3, 0.2)
                                                     : Eigen::Vector3d(0.2, 0.4 + 0.4 * q.y(), 0.8);
        else
          sum += Eigen::Vector3d(0.3 + p.x() / 400, 0.5, 0.6 - p.y() / 400);
      }
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = std::uint8_t(std::lround(255 * sum[c] / 16));
    }
  }
  return image;
}

// The square's outline in the image turned by `angle_rad`, corners in the same order.
Polygon2 TurnedSquare(double angle_rad) {
  const Eigen::Rotation2Dd rotation(angle_rad);
  Polygon2 corners;
  for (const Point2& c :
       {Point2(-0.5, -0.5), Point2(0.5, -0.5), Point2(0.5, 0.5), Point2(-0.5, 0.5)})
    corners.push_back(kCentre + rotation * (kSquareSide * c));
  return corners;
}

TEST(LayerMorphTest, EndpointsReproduceTheReferences) {
  const MorphSyntheticScene scene = MakeSlidingBoxScene();
  const LayerMorph morph(scene.a, scene.b, scene.regions);
  EXPECT_GT(ImagePsnrDb(morph.Render(0), scene.a), 40.0);
  EXPECT_GT(ImagePsnrDb(morph.Render(1), scene.b), 40.0);
}

TEST(LayerMorphTest, InBetweenFrameMatchesTheTruthAtSeveralT) {
  const MorphSyntheticScene scene = MakeSlidingBoxScene();
  const LayerMorph morph(scene.a, scene.b, scene.regions);
  for (double t : {0.25, 0.5, 0.75})
    EXPECT_GT(ImagePsnrDb(morph.Render(t), scene.RenderAt(t)), 28.0) << "t = " << t;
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

// A square turning by 90°: at t = 0.5 it is turned by 45° at full size. Vertex-path blending
// keeps the outline rigid; the linear blend shrinks it to 0.71 of its side.
TEST(LayerMorphTest, VertexPathBlendingFollowsATurningSquare) {
  const double quarter = std::numbers::pi / 2;
  MorphRegion square{"square", 2};
  square.a.outline = TurnedSquare(0);
  square.b.outline = TurnedSquare(quarter);
  MorphRegion background{"background", 1};
  background.a.outline = background.b.outline = {{-10, -10}, {106, -10}, {106, 106}, {-10, 106}};
  MorphRegions regions;
  regions.layers = {MorphLayer{"square", {square}, {}}, MorphLayer{"background", {background}, {}}};
  const ImageU8 a = RenderTurningSquare(0), b = RenderTurningSquare(quarter);
  const ImageU8 truth = RenderTurningSquare(quarter / 2);
  LayerMorphOptions options;
  const double psnr_linear = ImagePsnrDb(LayerMorph(a, b, regions, options).Render(0.5), truth);
  options.outline = OutlineBlend::kVertexPath;
  const double psnr_paths = ImagePsnrDb(LayerMorph(a, b, regions, options).Render(0.5), truth);
  std::printf("turning square at t = 0.5: linear %.2f dB, vertex paths %.2f dB\n", psnr_linear,
              psnr_paths);
  EXPECT_GE(psnr_paths, 30.0);
  EXPECT_GE(psnr_paths, psnr_linear + 6);
}

TEST(LayerMorphTest, RejectsBadInput) {
  const MorphSyntheticScene scene = MakeSlidingBoxScene();
  EXPECT_THROW(LayerMorph(scene.a, ImageU8(10, 10, 3), scene.regions), InputError);
  const LayerMorph morph(scene.a, scene.b, scene.regions);
  EXPECT_THROW(morph.Render(-0.5), InputError);
  EXPECT_THROW(morph.Render(2), InputError);
}

}  // namespace
}  // namespace rayset::morph

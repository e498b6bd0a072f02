#include "rayset/stereo/multiview_matching.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/stereo/metrics.h"
#include "rayset/stereo/weak_consistency.h"

namespace rayset::stereo {
namespace {

// A layered random-dot scene seen by a cols × rows lattice of views: a textured background at
// disparity 2, a rectangle at disparity 6 and a small square at disparity 9 in front of it.
// Each layer's texture is fixed in the coordinates of view (0, 0): view o's pixel p sees the
// layer point p + d · o (the inverse of the warps), so every view shows its own occlusions.
struct LayeredScene {
  ViewWarps warps;
  std::vector<ImageU8> images;
  std::vector<ImageF> truth;
};

LayeredScene MakeLayeredScene(int cols, int rows, int width, int height) {
  struct Layer {
    int disparity, x0, y0, x1, y1;  // the layer covers [x0, x1) × [y0, y1) in view (0, 0)
  };
  const int margin = 9 * std::max(cols, rows);
  const std::vector<Layer> layers = {
      // nearest first
      {9, width / 2, height / 2, width / 2 + 12, height / 2 + 10},
      {6, width / 4, height / 4, 3 * width / 4, 3 * height / 4},
      {2, -margin, -margin, width + 2 * margin, height + 2 * margin}};
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> value(0, 255);
  std::vector<ImageU8> textures;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    ImageU8 texture(width + 3 * margin, height + 3 * margin, 3);
    for (int y = 0; y < texture.height(); ++y)
      for (int x = 0; x < texture.width(); ++x)
        for (int c = 0; c < 3; ++c) texture.at(x, y, c) = std::uint8_t(value(rng));
    textures.push_back(std::move(texture));
  }
  std::vector<PixelIndex> positions;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) positions.push_back({c, r});
  LayeredScene scene{ViewWarps(positions, width, height), {}, {}};
  for (const PixelIndex& o : positions) {
    ImageU8 image(width, height, 3);
    ImageF truth(width, height, 1);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        for (std::size_t i = 0; i < layers.size(); ++i) {
          const Layer& l = layers[i];
          const int u = x + l.disparity * o[0], v = y + l.disparity * o[1];
          if (u < l.x0 || u >= l.x1 || v < l.y0 || v >= l.y1) continue;
          for (int c = 0; c < 3; ++c) image.at(x, y, c) = textures[i].at(u + margin, v + margin, c);
          truth.at(x, y) = float(l.disparity);
          break;
        }
    scene.images.push_back(std::move(image));
    scene.truth.push_back(std::move(truth));
  }
  return scene;
}

// The machinery of both directions (vertical pairs too) on random dots, with the colour-only
// cost. The defaults are chosen for rendered scenes (an 11 × 3 census, horizontal pairs only,
// docs/stereo.md).
MultiviewMatchingOptions SceneOptions() {
  MultiviewMatchingOptions options;
  options.cost.min_disparity = 0;
  options.cost.max_disparity = 15;
  options.cost.truncation = 20;
  options.cost.colour_weight = 1;
  options.cost.census_weight = 0;
  options.cost.window_radius = 2;
  options.schedule.reliability_tolerance = 0;
  options.schedule.occlusion_cost = 10;
  options.vertical_pairs = true;
  return options;
}

TEST(MultiviewMatchingTest, EveryViewOfALayeredSceneIsAccurate) {
  // Views wide against the range 0–15: a pair suggests no match within 15 pixels of the border
  // it compares across, which the views at the lattice's sides do not see through another pair.
  const LayeredScene scene = MakeLayeredScene(3, 3, 96, 72);
  const MultiviewResult result = MatchMultiview(scene.images, scene.warps, SceneOptions());
  EXPECT_EQ(result.num_pairs, 12);
  ASSERT_EQ(result.disparity_px.size(), 9u);
  for (int s = 0; s < 9; ++s) {
    const DisparityMetrics matched = EvaluateDisparity(result.matched_px[s], scene.truth[s]);
    const DisparityMetrics filled = EvaluateDisparity(result.disparity_px[s], scene.truth[s]);
    EXPECT_GE(matched.density(), 0.8) << "view " << s;
    EXPECT_LE(matched.error(), 0.01) << "view " << s;
    EXPECT_EQ(filled.density(), 1.0) << "view " << s;
    EXPECT_LE(filled.error(), 0.02) << "view " << s;
  }
  for (std::size_t i = 1; i < result.stages.size(); ++i)
    EXPECT_GE(result.stages[i].matches, result.stages[i - 1].matches);  // only added
}

TEST(MultiviewMatchingTest, MatchesAreWeaklyConsistentAcrossViews) {
  const LayeredScene scene = MakeLayeredScene(3, 2, 96, 64);
  const MultiviewResult result = MatchMultiview(scene.images, scene.warps, SceneOptions());
  std::int64_t matches = 0;
  for (const ImageF& map : result.matched_px)
    for (int y = 0; y < map.height(); ++y)
      for (int x = 0; x < map.width(); ++x) matches += std::isfinite(map.at(x, y));
  // The truth itself is weakly consistent (Lemma 1); a partial solution is weakly consistent
  // where its views hold values, so count only violations against a value that is present.
  EXPECT_EQ(CountWeakViolations(scene.truth, scene.warps), 0);
  std::int64_t occluding = 0;
  for (int s = 0; s < scene.warps.num_views(); ++s)
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 96; ++x) {
        const float d = result.matched_px[s].at(x, y);
        if (!std::isfinite(d)) continue;
        for (int t = 0; t < scene.warps.num_views(); ++t) {
          const PixelIndex q = scene.warps.Warp(s, t, x, y, int(d));
          if (t != s && scene.warps.Inside(q) && result.matched_px[t].at(q[0], q[1]) < d)
            ++occluding;
        }
      }
  EXPECT_GT(matches, 6 * 96 * 64 * 8 / 10);
  EXPECT_LE(occluding, matches / 1000);
}

TEST(MultiviewMatchingTest, RejectsMismatchedInput) {
  const LayeredScene scene = MakeLayeredScene(2, 1, 40, 30);
  std::vector<ImageU8> images = scene.images;
  images[1] = ImageU8(40, 31, 3);
  EXPECT_THROW(MatchMultiview(images, scene.warps, SceneOptions()), InputError);
  EXPECT_THROW(MatchMultiview({scene.images[0]}, scene.warps, SceneOptions()), InputError);
  const ViewWarps apart({{0, 0}, {2, 0}}, 40, 30);  // no adjacent views
  EXPECT_THROW(MatchMultiview(scene.images, apart, SceneOptions()), InputError);
  MultiviewMatchingOptions wide = SceneOptions();
  wide.cost.max_disparity = 35;  // wider than the views are high (vertical pairs)
  EXPECT_THROW(MatchMultiview(scene.images, scene.warps, wide), InputError);
}

}  // namespace
}  // namespace rayset::stereo

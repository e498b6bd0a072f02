#include "rayset/morph/region_scanline.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "rayset/morph/random_star_testing.h"

namespace rayset::morph {
namespace {

using testing::RandomStar;

// Independent truth: every region tested at every pixel centre.
ImageI32 BruteForce(const std::vector<PolygonWithHoles>& shapes, const std::vector<int>& priority,
                    int width, int height) {
  ImageI32 labels(width, height, 1, -1);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      int best = -1;
      for (int r = 0; r < int(shapes.size()); ++r)
        if (shapes[r].Contains(Point2(x + 0.5, y + 0.5)) &&
            (best < 0 || priority[r] > priority[best]))
          best = r;
      labels.at(x, y) = best;
    }
  }
  return labels;
}

TEST(RegionScanlineTest, MatchesPerPixelTestOnOverlappingRegionsWithHoles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> position(-10, 90);
  std::uniform_int_distribution<int> priority(0, 4), vertices(3, 12);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<PolygonWithHoles> shapes;
    std::vector<int> priorities;
    for (int r = 0; r < 6; ++r) {
      const Point2 centre(position(rng), position(rng));
      PolygonWithHoles shape;
      shape.outline = RandomStar(rng, centre, 12, 30, vertices(rng));
      if (r % 2 == 0) shape.holes.push_back(RandomStar(rng, centre, 2, 10, vertices(rng)));
      shapes.push_back(shape);
      priorities.push_back(priority(rng));  // ties are frequent: lower index must win
    }
    const ImageI32 expected = BruteForce(shapes, priorities, 80, 70);
    const ImageI32 labels = AssignRegionsByScanline(shapes, priorities, 80, 70);
    int mismatches = 0;
    for (int y = 0; y < 70; ++y)
      for (int x = 0; x < 80; ++x) mismatches += labels.at(x, y) != expected.at(x, y);
    EXPECT_EQ(mismatches, 0) << "trial " << trial;
  }
}

TEST(RegionScanlineTest, PolygonsBeyondTheFrameAndPixelCentres) {
  PolygonWithHoles big{{{-50, -50}, {200, -50}, {200, 200}, {-50, 200}}, {}};
  // [2, 5) × [1, 3) holds the centres of pixels x = 2..4 (x + 0.5 < 5), y = 1..2.
  PolygonWithHoles small{{{2, 1}, {5, 1}, {5, 3}, {2, 3}}, {}};
  const ImageI32 labels = AssignRegionsByScanline({big, small}, {0, 1}, 8, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 8; ++x)
      EXPECT_EQ(labels.at(x, y), (x >= 2 && x <= 4 && y >= 1 && y <= 2) ? 1 : 0) << x << "," << y;
}

}  // namespace
}  // namespace rayset::morph

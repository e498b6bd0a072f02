#include "rayset/spiral/ldi_surface.h"

#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::spiral {
namespace {

// A layered depth image of `width` × `height` pixels of 1 cm over a depth range of 1 m whose
// pixel (x, y) holds the layers `depths(x, y)` (metres, ascending; empty: none).
LayeredDepthImage MakeLdi(int width, int height,
                          const std::function<std::vector<double>(int, int)>& depths) {
  LayeredDepthImage ldi;
  ldi.width = width;
  ldi.height = height;
  ldi.max_depth_m = 1;
  ldi.offsets.push_back(0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (const double d : depths(x, y)) {
        ldi.depth_code.push_back(ldi.Quantise(d));
        for (int c = 0; c < 3; ++c) ldi.rgb.push_back(std::uint8_t(x + y));
      }
      ldi.offsets.push_back(std::uint32_t(ldi.depth_code.size()));
    }
  }
  return ldi;
}

constexpr double kPitch = 0.01;

TEST(LdiSurfaceTest, APlaneBecomesTwoTrianglesACellThatInterpolateIt) {
  // Depth 0.3 + 0.02 x − 0.015 y per pixel (inclination about 68°: joined).
  const auto plane = [](double x, double y) { return 0.3 + 0.02 * x - 0.015 * y; };
  const LayeredDepthImage ldi =
      MakeLdi(9, 7, [&](int x, int y) { return std::vector<double>{plane(x, y)}; });
  const LdiSurface surface = TriangulateLayers(ldi, kPitch, kPitch);
  ASSERT_EQ(surface.cells_x, 8);
  ASSERT_EQ(surface.cells_y, 6);
  EXPECT_EQ(surface.triangles.size(), std::size_t(2 * 8 * 6));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int c = 0; c < 8 * 6; ++c) {
    const int cx = c % 8, cy = c / 8;
    ASSERT_EQ(surface.offsets[c + 1] - surface.offsets[c], 2u);
    for (int k = 0; k < 20; ++k) {
      const double u = unit(rng), v = unit(rng);
      // Exactly one of the cell's two triangles holds (u, v), and interpolates the plane there.
      int holders = 0;
      for (std::uint32_t t = surface.offsets[c]; t < surface.offsets[c + 1]; ++t) {
        const LdiTriangle& triangle = surface.triangles[t];
        const std::array<double, 3> w = TriangleWeights(triangle, u, v);
        if (w[0] < 0 || w[1] < 0 || w[2] < 0) continue;
        ++holders;
        EXPECT_NEAR(w[0] + w[1] + w[2], 1, 1e-12);
        const std::array<double, 3> depths = {ldi.Depth(int(triangle.layer[0])),
                                              ldi.Depth(int(triangle.layer[1])),
                                              ldi.Depth(int(triangle.layer[2]))};
        const std::array<double, 3> p = TrianglePlane(triangle, depths);
        const double by_weights = w[0] * depths[0] + w[1] * depths[1] + w[2] * depths[2];
        EXPECT_NEAR(p[0] + p[1] * u + p[2] * v, by_weights, 1e-12);
        EXPECT_NEAR(by_weights, plane(cx + u, cy + v), 2 * ldi.max_depth_m / kDepthCodes);
      }
      EXPECT_EQ(holders, 1) << "cell " << c << " at " << u << ", " << v;
    }
  }
}

TEST(LdiSurfaceTest, StepsSteeperThanTheLimitAreNotJoined) {
  // Left half at 0.2 m, right half deeper by a step: 3 pitches are joined (71.6° < 75°),
  // 4 pitches (76°) are not.
  for (const double step_pitches : {3.0, 4.0}) {
    const LayeredDepthImage ldi = MakeLdi(6, 3, [&](int x, int) {
      return std::vector<double>{x < 3 ? 0.2 : 0.2 + step_pitches * kPitch};
    });
    const LdiSurface surface = TriangulateLayers(ldi, kPitch, kPitch);
    for (int cy = 0; cy < 2; ++cy) {
      const int c = cy * surface.cells_x + 2;  // between columns 2 and 3
      EXPECT_EQ(surface.offsets[c + 1] - surface.offsets[c], step_pitches < 3.5 ? 2u : 0u)
          << step_pitches << " pitches";
    }
    // The flat cells either side are whole.
    EXPECT_EQ(surface.offsets[1] - surface.offsets[0], 2u);
  }
}

TEST(LdiSurfaceTest, TwoSheetsGiveTwoMeshesAndAMissingCornerOneTriangle) {
  // Every pixel sees a sheet at 0.2 m and one at 0.6 m, except pixel (1, 1), which misses the
  // deeper one.
  const LayeredDepthImage ldi = MakeLdi(3, 3, [](int x, int y) {
    return x == 1 && y == 1 ? std::vector<double>{0.2} : std::vector<double>{0.2, 0.6};
  });
  const LdiSurface surface = TriangulateLayers(ldi, kPitch, kPitch);
  // Cell (0, 0): corner 3 is pixel (1, 1): the near sheet's two triangles and the deep sheet's
  // one without corner 3.
  ASSERT_EQ(surface.offsets[1] - surface.offsets[0], 3u);
  int deep = 0;
  for (std::uint32_t t = 0; t < 3; ++t) {
    const LdiTriangle& triangle = surface.triangles[t];
    const double depth = ldi.Depth(int(triangle.layer[0]));
    for (const std::uint32_t l : triangle.layer)
      EXPECT_NEAR(ldi.Depth(int(l)), depth, 1e-9) << "a triangle joins one sheet";
    if (depth > 0.4) {
      ++deep;
      EXPECT_EQ(triangle.omitted, 3);
    }
  }
  EXPECT_EQ(deep, 1);
}

TEST(LdiSurfaceTest, RejectsInclinationsOutsideTheOpenQuadrant) {
  const LayeredDepthImage ldi = MakeLdi(2, 2, [](int, int) { return std::vector<double>{0.5}; });
  LdiSurfaceOptions options;
  options.max_inclination_deg = 90;
  try {
    TriangulateLayers(ldi, kPitch, kPitch, options);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("inclination 90 degrees must lie in (0, 90)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rayset::spiral

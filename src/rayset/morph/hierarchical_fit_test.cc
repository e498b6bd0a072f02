#include "rayset/morph/hierarchical_fit.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::morph {
namespace {

// A two-channel image of two planes, with support 0 inside `hole` (x0, y0, x1, y1).
struct Ramp {
  ImageF image, support;
  int x0, y0, x1, y1;
  static float Value(int x, int y, int c) {
    return c == 0 ? 0.1f + 0.004f * x + 0.002f * y : 0.8f - 0.003f * y;
  }
  Ramp(int width, int height, int hx0, int hy0, int hx1, int hy1)
      : image(width, height, 2),
        support(width, height, 1, 1.f),
        x0(hx0),
        y0(hy0),
        x1(hx1),
        y1(hy1) {
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const bool hidden = x >= x0 && x < x1 && y >= y0 && y < y1;
        for (int c = 0; c < 2; ++c) image.at(x, y, c) = hidden ? 0.f : Value(x, y, c);
        if (hidden) support.at(x, y) = 0.f;
      }
    }
  }
  // Largest error of `filled` against the planes inside the hole.
  double MaxHoleError(const ImageF& filled) const {
    double worst = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        for (int c = 0; c < 2; ++c)
          worst = std::max(worst, double(std::abs(filled.at(x, y, c) - Value(x, y, c))));
    return worst;
  }
};

TEST(HierarchicalFitTest, KnownPixelsKeepTheirValues) {
  const Ramp ramp(64, 48, 20, 10, 40, 30);
  const ImageF filled = HierarchicalPolynomialFit(ramp.image, ramp.support);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x)
      if (ramp.support.at(x, y) == 1.f) {
        for (int c = 0; c < 2; ++c) EXPECT_EQ(filled.at(x, y, c), ramp.image.at(x, y, c));
      }
}

TEST(HierarchicalFitTest, FirstOrderFitContinuesPlanesIntoHoles) {
  // A hole inside the image and one against its border (one-sided extrapolation).
  for (const Ramp& ramp : {Ramp(96, 64, 30, 20, 60, 44), Ramp(96, 64, 70, 10, 96, 54)}) {
    HierarchicalFitOptions plane, mean;
    mean.degree = 0;
    const double plane_error =
        ramp.MaxHoleError(HierarchicalPolynomialFit(ramp.image, ramp.support, plane));
    const double mean_error =
        ramp.MaxHoleError(HierarchicalPolynomialFit(ramp.image, ramp.support, mean));
    EXPECT_LT(plane_error, 0.02);  // the planes span 0.1 to 0.6 across the image
    EXPECT_GT(mean_error, 2 * plane_error);
  }
}

TEST(HierarchicalFitTest, ConstantStaysConstantAndNothingKnownGivesZero) {
  ImageF image(40, 30, 1, 0.25f), support(40, 30, 1, 0.f);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x)
      if ((x * 7 + y * 3) % 11 == 0) support.at(x, y) = 0.7f;  // scattered, partly known
  const ImageF filled = HierarchicalPolynomialFit(image, support);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) EXPECT_NEAR(filled.at(x, y), 0.25f, 1e-6);
  const ImageF none = HierarchicalPolynomialFit(image, ImageF(40, 30, 1, 0.f));
  EXPECT_EQ(none.at(17, 11), 0.f);
}

TEST(HierarchicalFitTest, RejectsBadInput) {
  HierarchicalFitOptions options;
  options.degree = 2;
  EXPECT_THROW(options.Check(), InputError);
  EXPECT_THROW(HierarchicalPolynomialFit(ImageF(4, 4, 3), ImageF(4, 5, 1)), InputError);
}

}  // namespace
}  // namespace rayset::morph

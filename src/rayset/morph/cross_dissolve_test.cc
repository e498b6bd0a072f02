#include "rayset/morph/cross_dissolve.h"

#include <gtest/gtest.h>

namespace rayset::morph {
namespace {

TEST(CrossDissolveTest, BlendsPerPixel) {
  ImageU8 a(3, 2, 3, 0), b(3, 2, 3, 200);
  a.at(1, 1, 2) = 100;
  const ImageU8 mid = CrossDissolve(a, b, 0.25);
  EXPECT_EQ(mid.at(0, 0, 0), 50);
  EXPECT_EQ(mid.at(1, 1, 2), 125);
  EXPECT_EQ(CrossDissolve(a, b, 0).at(1, 1, 2), 100);
  EXPECT_EQ(CrossDissolve(a, b, 1).at(1, 1, 2), 200);
}

TEST(CrossDissolveTest, RejectsBadInput) {
  EXPECT_THROW(CrossDissolve(ImageU8(3, 2, 3), ImageU8(3, 3, 3), 0.5), InputError);
  EXPECT_THROW(CrossDissolve(ImageU8(3, 2, 3), ImageU8(3, 2, 3), 1.5), InputError);
  EXPECT_THROW(CheckMorphT(-0.01), InputError);
}

}  // namespace
}  // namespace rayset::morph

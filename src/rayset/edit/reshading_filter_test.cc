#include "rayset/edit/reshading_filter.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/edit/test_rayset.h"

namespace rayset::edit {
namespace {

using testing::ParallelTestRayset;

// A 4x3 rayset whose colours are distinct: sample i has (i/12, 1 − i/12, (i mod 3)/2).
struct Fixture {
  ParallelTestRayset rayset{Lattice({{"u", 4, 0, 1}, {"v", 3, 0, 1}})};
  AttributeStore store{12};
  Fixture() {
    AttributeChannel& color = store.Add(channel::kColor, 3);
    for (int i = 0; i < 12; ++i) {
      color.at(i)[0] = i / 12.f;
      color.at(i)[1] = 1 - i / 12.f;
      color.at(i)[2] = (i % 3) / 2.f;
    }
  }
  Eigen::Vector3f Color(int i) const {
    const float* c = store.Get(channel::kColor).at(i);
    return {c[0], c[1], c[2]};
  }
};

TEST(GlobalReshadingTest, GammaMatchesItsClosedForm) {
  Fixture f;
  const Fixture original;
  GammaFilter(2.0).Apply(f.rayset, f.store);
  for (int i = 0; i < 12; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(f.Color(i)[k], std::sqrt(original.Color(i)[k]), 1e-6);
}

TEST(GlobalReshadingTest, BrightnessContrastMatchesItsClosedForm) {
  Fixture f;
  const Fixture original;
  BrightnessContrastFilter(-0.1, 1.5).Apply(f.rayset, f.store);
  for (int i = 0; i < 12; ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(f.Color(i)[k], (original.Color(i)[k] - 0.5) * 1.5 + 0.5 - 0.1, 1e-6);
}

TEST(GlobalReshadingTest, ColorMatrixMultipliesEachColour) {
  Fixture f;
  const Fixture original;
  Mat3 m;
  m << 0.393, 0.769, 0.189, 0.349, 0.686, 0.168, 0.272, 0.534, 0.131;
  ColorMatrixFilter(m).Apply(f.rayset, f.store);
  for (int i = 0; i < 12; ++i) {
    const Vec3 expected = m * original.Color(i).cast<double>();
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(f.Color(i)[k], expected[k], 1e-6);
  }
}

TEST(GlobalReshadingTest, LookupTableInterpolatesAndClamps) {
  const LookupTableFilter lut({0.f, 0.8f, 1.f});
  float rgb[6] = {0.f, 0.25f, 0.5f, 0.75f, -1.f, 2.f};
  lut.Map(rgb, 2);
  EXPECT_FLOAT_EQ(rgb[0], 0.f);
  EXPECT_FLOAT_EQ(rgb[1], 0.4f);
  EXPECT_FLOAT_EQ(rgb[2], 0.8f);
  EXPECT_FLOAT_EQ(rgb[3], 0.9f);
  EXPECT_FLOAT_EQ(rgb[4], 0.f);
  EXPECT_FLOAT_EQ(rgb[5], 1.f);
  EXPECT_THROW(LookupTableFilter({1.f}), InputError);
}

TEST(GlobalReshadingTest, FiltersApplyInOrder) {
  Fixture f;
  const Fixture original;
  ApplyReshading({std::make_shared<BrightnessContrastFilter>(0.5, 1),
                  std::make_shared<BrightnessContrastFilter>(0, 2)},
                 f.rayset, f.store);
  for (int i = 0; i < 12; ++i)
    EXPECT_NEAR(f.Color(i)[0], (original.Color(i)[0] + 0.5 - 0.5) * 2 + 0.5, 1e-6);
}

TEST(GlobalReshadingTest, ChecksTheStore) {
  Fixture f;
  AttributeStore wrong_size(5);
  wrong_size.Add(channel::kColor, 3);
  EXPECT_THROW(GammaFilter(2).Apply(f.rayset, wrong_size), InputError);
  AttributeStore no_color(12);
  EXPECT_THROW(GammaFilter(2).Apply(f.rayset, no_color), InputError);
  EXPECT_THROW(GammaFilter(0), InputError);
  EXPECT_THROW(BrightnessContrastFilter(0, -1), InputError);
}

}  // namespace
}  // namespace rayset::edit

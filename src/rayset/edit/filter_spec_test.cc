#include "rayset/edit/filter_spec.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/core/input_error_message.h"
#include "rayset/edit/light_slab_filters.h"

namespace rayset::edit {
namespace {

// A slab lattice: u, v over [-1, 1] (5 samples), s, t over [-2, 2] (33 samples, step 0.125).
Lattice SlabLattice() {
  return Lattice(
      {{"u", 5, -1, 0.5}, {"v", 5, -1, 0.5}, {"s", 33, -2, 0.125}, {"t", 33, -2, 0.125}});
}

Params Point(double u, double v, double s, double t) {
  Params p(4);
  p << u, v, s, t;
  return p;
}

TEST(ParseFilterSpecTest, ReadsNameAndParameters) {
  const FilterSpec spec = ParseFilterSpec("ripple-h:k=0.5, lambda = 2");
  EXPECT_EQ(spec.name, "ripple-h");
  ASSERT_EQ(spec.params.size(), 2u);
  EXPECT_EQ(spec.params[0], std::make_pair(std::string("k"), std::string("0.5")));
  EXPECT_EQ(spec.params[1], std::make_pair(std::string("lambda"), std::string("2")));
  EXPECT_TRUE(ParseFilterSpec("random").params.empty());
}

TEST(ParseFilterSpecTest, RejectsMalformedSpecs) {
  EXPECT_THROW(ParseFilterSpec(""), InputError);
  EXPECT_THROW(ParseFilterSpec(":k=1"), InputError);
  EXPECT_THROW(ParseFilterSpec("random:"), InputError);
  EXPECT_THROW(ParseFilterSpec("random:k"), InputError);
  EXPECT_THROW(ParseFilterSpec("random:k="), InputError);
  EXPECT_THROW(ParseFilterSpec("random:k=1,k=2"), InputError);
}

TEST(MakeDistortionFilterTest, UnknownNamesAndKeysListTheKnownOnes) {
  const Lattice lattice = SlabLattice();
  const std::string unknown =
      InputErrorMessage([&] { MakeDistortionFilter(ParseFilterSpec("swirl"), lattice); });
  EXPECT_NE(unknown.find("unknown distortion filter 'swirl'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("ripple-circular"), std::string::npos) << unknown;
  const std::string key = InputErrorMessage(
      [&] { MakeDistortionFilter(ParseFilterSpec("ripple-v:k=1,phase=2"), lattice); });
  EXPECT_NE(key.find("no parameter 'phase'"), std::string::npos) << key;
  EXPECT_NE(key.find("k, lambda"), std::string::npos) << key;
  EXPECT_THROW(MakeDistortionFilter(ParseFilterSpec("ripple-h:k=abc"), lattice), InputError);
  EXPECT_THROW(MakeDistortionFilter(ParseFilterSpec("ripple-h:k=1 2"), lattice), InputError);
  EXPECT_THROW(MakeDistortionFilter(ParseFilterSpec("ripple-h:lambda=0"), lattice), InputError);
  EXPECT_THROW(MakeDistortionFilter(ParseFilterSpec("random:seed=1.5"), lattice), InputError);
}

TEST(MakeDistortionFilterTest, GivenParametersReachTheFilter) {
  const DistortionFilterPtr filter =
      MakeDistortionFilter(ParseFilterSpec("ripple-h:k=0.25,lambda=0.5"), SlabLattice());
  const Params p = Point(0.1, 0.2, 0.3, 0.4);
  EXPECT_NEAR((*filter)(p)[kSlabS], 0.3 + 0.25 * std::sin(0.4 / 0.5), 1e-12);
}

TEST(MakeDistortionFilterTest, DefaultsFollowTheLattice) {
  const Lattice lattice = SlabLattice();
  const double span_uv = 2, span_st = 4;
  const Params p = Point(0.1, 0.2, 0.3, 0.4);

  const Params wide = (*MakeDistortionFilter(ParseFilterSpec("wide-angle"), lattice))(p);
  EXPECT_NEAR(wide[kSlabU], 0.1 + 0.75 * span_uv / span_st * 0.3, 1e-12);

  const double lambda = span_st / (12 * std::numbers::pi);
  const Params ripple_h = (*MakeDistortionFilter(ParseFilterSpec("ripple-h"), lattice))(p);
  EXPECT_NEAR(ripple_h[kSlabS], 0.3 + span_st / 64 * std::sin(0.4 / lambda), 1e-12);
  const Params ripple_v = (*MakeDistortionFilter(ParseFilterSpec("ripple-v"), lattice))(p);
  EXPECT_NEAR(ripple_v[kSlabV], 0.2 + span_uv / 4 * std::sin(0.4 / lambda), 1e-12);

  // The lattice's (s, t) samples are centred on 0, so this is Eq. 3-17 about the origin.
  const Params circular = (*MakeDistortionFilter(ParseFilterSpec("ripple-circular"), lattice))(p);
  const double offset = span_st / 100 * std::sin(0.5 / (span_st / (16 * std::numbers::pi)));
  EXPECT_NEAR(circular[kSlabS], 0.3 + offset, 1e-12);
  EXPECT_NEAR(circular[kSlabT], 0.4 + offset, 1e-12);

  const double mean_step = (0.5 + 0.5 + 0.125 + 0.125) / 4;
  const Params random = (*MakeDistortionFilter(ParseFilterSpec("random"), lattice))(p);
  for (int d = 0; d < 4; ++d) EXPECT_LE(std::abs(random[d] - p[d]), 2 * mean_step);
}

TEST(MakeDistortionFilterTest, TwoDimensionalRaysetsTakeTheImageFilters) {
  const Lattice image({{"x", 65, 0, 1}, {"y", 49, 0, 1}});
  Params p(2);
  p << 10, 20;
  const Params rippled =
      (*MakeDistortionFilter(ParseFilterSpec("ripple-h:k=2,lambda=3"), image))(p);
  EXPECT_NEAR(rippled[0], 10 + 2 * std::sin(20 / 3.0), 1e-12);
  EXPECT_EQ(rippled[1], 20);
  EXPECT_NO_THROW(MakeDistortionFilter(ParseFilterSpec("ripple-circular"), image));
  EXPECT_NO_THROW(MakeDistortionFilter(ParseFilterSpec("random"), image));
  const std::string wide =
      InputErrorMessage([&] { MakeDistortionFilter(ParseFilterSpec("wide-angle"), image); });
  EXPECT_NE(wide.find("does not apply to a 2D rayset"), std::string::npos) << wide;
  EXPECT_THROW(MakeDistortionFilter(ParseFilterSpec("ripple-v"), image), InputError);
}

// Eq. 3-12 on a 2×2 grid spanning a 65×49 image: bilinear between the corner velocities.
TEST(MakeDistortionFilterTest, WarpSamplesItsVelocityFieldOnAGridOverTheImage) {
  const Lattice image({{"x", 65, 0.5, 1}, {"y", 49, 0.5, 1}});
  const DistortionFilterPtr warp =
      MakeDistortionFilter(ParseFilterSpec("warp:grid=2 2,dx=0 8 0 8,dy=0 0 4 4"), image);
  for (const auto& [x, y] : {std::pair{0.5, 0.5}, {64.5, 48.5}, {32.5, 12.5}}) {
    Params p(2);
    p << x, y;
    const Params q = (*warp)(p);
    EXPECT_NEAR(q[0], x + 8 * (x - 0.5) / 64, 1e-5) << x;
    EXPECT_NEAR(q[1], y + 4 * (y - 0.5) / 48, 1e-5) << y;
  }
  EXPECT_THROW(MakeDistortionFilter(ParseFilterSpec("warp:grid=2 2,dx=0 8 0,dy=0 0 4 4"), image),
               InputError);
  EXPECT_THROW(MakeDistortionFilter(ParseFilterSpec("warp:grid=1 2,dx=0 8,dy=0 0"), image),
               InputError);
  EXPECT_THROW(MakeDistortionFilter(ParseFilterSpec("warp:dx=0"), image), InputError);
  EXPECT_THROW(
      MakeDistortionFilter(ParseFilterSpec("warp:grid=2 2,dx=0 0 0 0,dy=0 0 0 0"), SlabLattice()),
      InputError);
}

TEST(MakeDistortionFilterTest, ConcentricMosaicsRippleTheirColumnsByHeight) {
  const Lattice volume({{"r", 3, 0, 1}, {"a", 3, 0, 1}, {"v", 3, 0, 1}});
  Params p(3);
  p << 0.5, 1, 20;
  const Params rippled =
      (*MakeDistortionFilter(ParseFilterSpec("ripple-h:k=0.2,lambda=3"), volume))(p);
  EXPECT_EQ(rippled[0], 0.5);
  EXPECT_NEAR(rippled[1], 1 + 0.2 * std::sin(20 / 3.0), 1e-12);
  EXPECT_EQ(rippled[2], 20);
  EXPECT_NO_THROW(MakeDistortionFilter(ParseFilterSpec("random"), volume));
  for (const char* name : {"ripple-circular", "ripple-v", "wide-angle"})
    EXPECT_THROW(MakeDistortionFilter(ParseFilterSpec(name), volume), InputError) << name;
}

TEST(MakeReshadingFilterTest, NamesKeysAndValuesAreChecked) {
  const Lattice lattice = SlabLattice();
  const std::string unknown =
      InputErrorMessage([&] { MakeReshadingFilter(ParseFilterSpec("sepia"), lattice); });
  EXPECT_NE(unknown.find("unknown re-shading filter 'sepia'"), std::string::npos) << unknown;
  EXPECT_THROW(MakeReshadingFilter(ParseFilterSpec("gamma:g=2"), lattice), InputError);
  EXPECT_THROW(MakeReshadingFilter(ParseFilterSpec("gamma:gamma=-1"), lattice), InputError);
  EXPECT_THROW(MakeReshadingFilter(ParseFilterSpec("color-matrix"), lattice), InputError);
  EXPECT_THROW(MakeReshadingFilter(ParseFilterSpec("color-matrix:m=1 0 0"), lattice), InputError);
  EXPECT_THROW(MakeReshadingFilter(ParseFilterSpec("lut:values=1"), lattice), InputError);
  EXPECT_THROW(MakeReshadingFilter(ParseFilterSpec("paint:w=0 1"), lattice), InputError);
  EXPECT_THROW(MakeReshadingFilter(ParseFilterSpec("paint:s=1 0"), lattice), InputError);
  EXPECT_THROW(MakeReshadingFilter(ParseFilterSpec("paint:opacity=2"), lattice), InputError);
  EXPECT_THROW(MakeReshadingFilter(ParseFilterSpec("relight"), lattice), InputError);
  EXPECT_EQ(MakeReshadingFilter(ParseFilterSpec("paint:s=-1 1,t=0 2,color=0 1 0"), lattice)->name(),
            "paint");
  EXPECT_EQ(MakeReshadingFilter(ParseFilterSpec("relight:position=0 0 1"), lattice)->name(),
            "relight");
  EXPECT_EQ(
      MakeReshadingFilter(ParseFilterSpec("color-matrix:m=1 0 0 0 1 0 0 0 1"), lattice)->name(),
      "color-matrix");
}

TEST(MakeReshadingFilterTest, GlobalFiltersMapColoursAsNamed) {
  const Lattice lattice = SlabLattice();
  const auto map = [&](const std::string& text, float value) {
    const auto filter = std::dynamic_pointer_cast<const GlobalReshadingFilter>(
        MakeReshadingFilter(ParseFilterSpec(text), lattice));
    float rgb[3] = {value, value, value};
    filter->Map(rgb, 1);
    return rgb[0];
  };
  EXPECT_NEAR(map("gamma", 0.25f), std::pow(0.25, 1 / 2.2), 1e-6);
  EXPECT_NEAR(map("brightness-contrast:brightness=0.1,contrast=2", 0.7f), 0.2 * 2 + 0.5 + 0.1,
              1e-6);
  EXPECT_NEAR(map("lut:values=0 1 0", 0.25f), 0.5, 1e-6);
}

}  // namespace
}  // namespace rayset::edit

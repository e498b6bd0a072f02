#include "rayset/morph/morph_regions_from_geometry.h"

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::morph {
namespace {

// Two parallel views 0.4 m apart looking along +y, z up.
std::vector<PinholeCamera> TwoViews() {
  Intrinsics k;
  k.width = 64;
  k.height = 48;
  k.fx = k.fy = 60;
  k.cx = 32;
  k.cy = 24;
  std::vector<PinholeCamera> views;
  for (double x : {-0.2, 0.2}) {
    const Vec3 center(x, 0, 0);
    views.emplace_back(k, LookAt(center, center + Vec3::UnitY(), Vec3::UnitZ()));
  }
  return views;
}

// A square of side `side` facing −y, centred at `center`.
ScenePolygon FacingSquare(const std::string& name, const Vec3& center, double side) {
  const double h = side / 2;
  return {name,
          {center + Vec3(-h, 0, -h), center + Vec3(h, 0, -h), center + Vec3(h, 0, h),
           center + Vec3(-h, 0, h)}};
}

TEST(MorphRegionsFromGeometryTest, NearerPolygonIsInFrontAndInAnUpperLayer) {
  const std::vector<PinholeCamera> views = TwoViews();
  // Listed back first: the order must come from the geometry, not the list.
  std::vector<ScenePolygon> polygons = {FacingSquare("back", Vec3(0, 5, 0), 8),
                                        FacingSquare("front", Vec3(0, 2, 0), 0.5)};
  const Vec3 feature_p(-0.1, 2, 0), feature_q(0.2, 2, 0.1);
  polygons[1].features = {{feature_p, feature_q}};
  const MorphRegions regions = MorphRegionsFromPolygons(polygons, views);
  ASSERT_EQ(regions.layers.size(), 2u);
  ASSERT_EQ(regions.layers[0].regions.size(), 1u);
  ASSERT_EQ(regions.layers[1].regions.size(), 1u);
  const MorphRegion& front = regions.layers[0].regions[0];
  const MorphRegion& back = regions.layers[1].regions[0];
  EXPECT_EQ(front.name, "front");
  EXPECT_GT(front.priority, back.priority);
  EXPECT_TRUE(regions.FillsFromBoth(0));
  // The outlines are the projections, vertex by vertex.
  for (std::size_t i = 0; i < polygons[1].vertices.size(); ++i) {
    Vec2 a, b;
    ASSERT_TRUE(views[0].Project(polygons[1].vertices[i], &a));
    ASSERT_TRUE(views[1].Project(polygons[1].vertices[i], &b));
    EXPECT_LT((front.a.outline[i] - a).norm(), 1e-9);
    EXPECT_LT((front.b.outline[i] - b).norm(), 1e-9);
  }
  // So are the features.
  ASSERT_EQ(front.features_a.size(), 1u);
  ASSERT_EQ(front.features_b.size(), 1u);
  Vec2 pa, qb;
  ASSERT_TRUE(views[0].Project(feature_p, &pa));
  ASSERT_TRUE(views[1].Project(feature_q, &qb));
  EXPECT_LT((front.features_a[0].p - pa).norm(), 1e-9);
  EXPECT_LT((front.features_b[0].q - qb).norm(), 1e-9);
}

TEST(MorphRegionsFromGeometryTest, PolygonsThatNeverOverlapShareALayer) {
  const MorphRegions regions = MorphRegionsFromPolygons(
      {FacingSquare("left", Vec3(-0.6, 3, 0), 0.4), FacingSquare("right", Vec3(0.6, 4, 0), 0.4)},
      TwoViews());
  ASSERT_EQ(regions.layers.size(), 1u);
  EXPECT_EQ(regions.layers[0].regions.size(), 2u);
}

TEST(MorphRegionsFromGeometryTest, RejectsWhatRegionsCannotRepresent) {
  const std::vector<PinholeCamera> views = TwoViews();
  // A square in the plane x = 0 between the cameras: each sees a different side of it.
  const ScenePolygon edge_on = {
      "edge-on", {Vec3(0, 2, -0.2), Vec3(0, 2.4, -0.2), Vec3(0, 2.4, 0.2), Vec3(0, 2, 0.2)}};
  EXPECT_THROW(MorphRegionsFromPolygons({edge_on}, views), InputError);
  // Two squares crossing each other.
  const ScenePolygon tilted = {
      "tilted",
      {Vec3(-0.5, 2.5, -0.5), Vec3(0.5, 3.5, -0.5), Vec3(0.5, 3.5, 0.5), Vec3(-0.5, 2.5, 0.5)}};
  EXPECT_THROW(MorphRegionsFromPolygons({FacingSquare("flat", Vec3(0, 3, 0), 1), tilted}, views),
               InputError);
  // A vertex behind the cameras.
  EXPECT_THROW(MorphRegionsFromPolygons({FacingSquare("behind", Vec3(0, -1, 0), 1)}, views),
               InputError);
}

}  // namespace
}  // namespace rayset::morph

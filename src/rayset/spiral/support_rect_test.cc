#include "rayset/spiral/support_rect.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/spiral/spiral_test_scene.h"

namespace rayset::spiral {
namespace {

TEST(BoxSupportRects, FacesPointOutwardAndEncloseTheObject) {
  const scene::Scene scene = testing::MakeTestSphereScene(0);
  const std::vector<SupportRect> rects = BoxSupportRects(scene.bounds(), 0.02, 40);
  ASSERT_EQ(rects.size(), 6u);
  for (const SupportRect& rect : rects) {
    const Vec3 centre = rect.rectangle.At(0.5, 0.5);
    EXPECT_GT(rect.rectangle.normal().dot(centre - scene.bounds().center()), 0.5);
    EXPECT_EQ(rect.width_px, int(std::lround(rect.rectangle.a_axis.norm() * 40)));
  }
  EXPECT_NO_THROW(CheckEnclosesObject(rects, scene));
  // A face moved into the sphere no longer encloses it.
  std::vector<SupportRect> cut = rects;
  cut[0].rectangle.origin -= 0.3 * cut[0].rectangle.normal();
  EXPECT_THROW(CheckEnclosesObject(cut, scene), InputError);
}

TEST(SetPerspectiveCentres, CentresLieOnTheNormalThroughEachCentre) {
  const scene::Scene scene = testing::MakeTestSphereScene(0);
  std::vector<SupportRect> rects = BoxSupportRects(scene.bounds(), 0.02, 8);
  SetPerspectiveCentres(2, &rects);
  for (const SupportRect& rect : rects) {
    ASSERT_TRUE(rect.centre_of_projection.has_value());
    const Vec3 offset = *rect.centre_of_projection - rect.rectangle.At(0.5, 0.5);
    EXPECT_NEAR((offset - 2 * rect.rectangle.normal()).norm(), 0, 1e-12);
  }
  EXPECT_NO_THROW(CheckEnclosesObject(rects, scene));
  // A centre behind its rectangle cannot project the object onto it.
  rects[1].centre_of_projection = rects[1].rectangle.At(0.5, 0.5) - rects[1].rectangle.normal();
  EXPECT_THROW(CheckEnclosesObject(rects, scene), InputError);
  EXPECT_THROW(SetPerspectiveCentres(0, &rects), InputError);
}

}  // namespace
}  // namespace rayset::spiral

#include "rayset/render/disparity_search.h"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "rayset/render/camera_field_render.h"
#include "rayset/render/synthetic_field.h"

namespace rayset::render {
namespace {

// The layered synthetic scene seen by a 3 × 3 planar field of 96 × 72 views, with disparities.
CameraField LayersField() {
  Intrinsics k;
  k.width = 96;
  k.height = 72;
  k.fx = k.fy = 72;
  k.cx = 48;
  k.cy = 36;
  return MakeSyntheticField(SyntheticFieldScene::Layers(), PlanarGridCameras(3, 3, 0.5, k), true);
}

// The tile bound is an acceleration only: searching with it must find exactly what the plain
// one-pixel walk of Fig. 6-9 finds, for cameras in front of, on and behind the surface.
TEST(DisparitySearch, SkippingByTheTileBoundChangesNoRay) {
  const CameraField field = LayersField();
  // The same views without their bounds.
  std::vector<FieldView> plain = field.views();
  for (FieldView& view : plain) view.disparity_bound = TileMaxMap();
  const DisparityRange range = ResolveDisparityRange(field, FieldRenderOptions());
  const DisparitySearchOptions options;
  int found = 0, compared = 0;
  for (const double depth : {-1.0, 0.0, 0.7}) {
    PinholeCamera camera = field.Rayset().IdealCamera(0.6, 1.3);
    camera = PinholeCamera(camera.intrinsics(),
                           LookAt(camera.center() + Vec3(0, 0, depth) + Vec3(0.1, -0.05, 0),
                                  camera.center() + Vec3(0.3, 0.2, 4), -Vec3::UnitY()));
    const FieldRayBuilder builder(field, camera);
    std::vector<FieldRay> rays(builder.width());
    for (int y = 0; y < builder.height(); ++y) {
      builder.Row(y, rays.data());
      for (FieldRay& ray : rays) {
        if (!ray.in_field) continue;
        float with_bound[3] = {-1, -1, -1}, without[3] = {-1, -1, -1};
        const bool a = DisparitySearchRay(ray, range, options, with_bound);
        for (int i = 0; i < ray.count; ++i)
          ray.refs[i].view = &plain[std::size_t(ray.refs[i].view - field.views().data())];
        const bool b = DisparitySearchRay(ray, range, options, without);
        ASSERT_EQ(a, b) << "pixel row " << y;
        for (int c = 0; c < 3; ++c) ASSERT_EQ(with_bound[c], without[c]);
        found += a;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 10000);
  EXPECT_GT(found, compared / 2);
}

// The row search pipelines its rays and sets up four references at once in vectors: it must
// find per ray, bit for bit, what DisparitySearchRay finds, with rays outside the field among
// them and references clipped to the map and to the view's front, for cameras in front of, on
// and behind the surface.
TEST(DisparitySearch, RowFindsWhatEachRayFinds) {
  const CameraField field = LayersField();
  const DisparityRange range = ResolveDisparityRange(field, FieldRenderOptions());
  const DisparitySearchOptions options;
  int outside = 0, hits = 0, rays_in_field = 0;
  for (const double depth : {-1.0, 0.0, 0.7}) {
    PinholeCamera camera = field.Rayset().IdealCamera(0.6, 1.3);
    camera = PinholeCamera(camera.intrinsics(),
                           LookAt(camera.center() + Vec3(0.1, -0.05, depth),
                                  camera.center() + Vec3(0.3, 0.2, 4), -Vec3::UnitY()));
    const FieldRayBuilder builder(field, camera);
    const int w = builder.width();
    std::vector<FieldRay> rays(w);
    std::vector<float> row_rgb(3 * std::size_t(w), -1);
    std::vector<std::uint8_t> found(w);
    for (int y = 0; y < builder.height(); ++y) {
      builder.Row(y, rays.data());
      DisparitySearchRow(rays.data(), w, range, options, row_rgb.data(), found.data());
      for (int x = 0; x < w; ++x) {
        if (!rays[x].in_field) {
          ASSERT_EQ(found[x], 0);
          ++outside;
          continue;
        }
        ++rays_in_field;
        float rgb[3];
        ASSERT_EQ(bool(found[x]), DisparitySearchRay(rays[x], range, options, rgb))
            << x << " " << y;
        if (!found[x]) continue;
        for (int c = 0; c < 3; ++c) ASSERT_EQ(row_rgb[3 * std::size_t(x) + c], rgb[c]);
        ++hits;
      }
    }
  }
  EXPECT_GT(outside, 0);
  EXPECT_GT(hits, rays_in_field / 2);
}

}  // namespace
}  // namespace rayset::render

#include "rayset/render/field_disparities.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/core/image_metrics.h"
#include "rayset/render/camera_field_render.h"
#include "rayset/render/synthetic_field.h"

namespace rayset::render {
namespace {

// The share of a view's pixels (where the truth is finite) whose value lies within 1 px of it.
double ShareWithinOnePixel(const ImageF& map, const ImageF& truth) {
  std::int64_t good = 0, known = 0;
  for (int y = 0; y < truth.height(); ++y)
    for (int x = 0; x < truth.width(); ++x) {
      if (!std::isfinite(truth.at(x, y))) continue;
      ++known;
      good += std::isfinite(map.at(x, y)) && std::abs(map.at(x, y) - truth.at(x, y)) <= 1;
    }
  return double(good) / double(known);
}

// The field's own maps replaced by computed ones: a copy with the computed maps attached.
CameraField WithMaps(CameraField field, const FieldDisparities& maps) {
  field.SetDisparities(maps.disparity_px);
  return field;
}

double Psnr(const CameraField& field, const PinholeCamera& camera, const ImageU8& truth,
            FieldMethod method) {
  FieldRenderOptions options;
  options.method = method;
  return ImagePsnrDb(U8FromUnit(RenderCameraField(field, camera, options).color), truth);
}

TEST(FieldDisparities, PlanarFieldByMultiviewMatchingWithTheRangeFromTheData) {
  const CameraField field =
      MakeSyntheticField(SyntheticFieldScene::Layers(),
                         PlanarGridCameras(3, 3, 0.5, SyntheticFieldIntrinsics(160)), true);
  const FieldDisparities maps = ComputeFieldDisparities(field, {});
  ASSERT_TRUE(maps.estimate.has_value());
  std::printf("%s\n", maps.estimate->Describe().c_str());
  // The truth spans 5–12 px: the range covers it, and is not wildly wider (the smooth
  // textures are nearly periodic: a few corners match a period away).
  EXPECT_LE(maps.min_disparity, 5);
  EXPECT_GE(maps.max_disparity, 12);
  EXPECT_LE(maps.max_disparity, 32);
  EXPECT_TRUE(maps.warnings.empty());
  ASSERT_EQ(maps.disparity_px.size(), field.views().size());
  for (std::size_t v = 0; v < field.views().size(); ++v) {
    const double share = ShareWithinOnePixel(maps.disparity_px[v], field.views()[v].disparity);
    std::printf("view %zu: %.1f %% within 1 px\n", v, 100 * share);
    EXPECT_GE(share, 0.9) << "view " << v;
  }
}

// The target of the cylindrical field: disparities from the project's own matching make the
// combined method beat linear interpolation by 6 dB and colour matching by 2 dB.
TEST(FieldDisparities, CylindricalFieldByRectifiedPairs) {
  const SyntheticFieldScene scene = SyntheticFieldScene::Object();
  const double arc = 80 * std::numbers::pi / 180;
  const CameraField truth_field = MakeSyntheticField(
      scene, CylinderGridCameras(9, 2, 4.0, arc, 0.5, true, SyntheticFieldIntrinsics(160)), true);
  ASSERT_EQ(truth_field.surface().kind(), "cylinder");
  const FieldDisparities maps = ComputeFieldDisparities(truth_field, {});
  ASSERT_TRUE(maps.estimate.has_value());
  std::printf("%s\n", maps.estimate->Describe().c_str());
  EXPECT_LE(maps.min_disparity, truth_field.min_disparity_px());
  EXPECT_GE(maps.max_disparity, truth_field.max_disparity_px());
  for (std::size_t v = 0; v < truth_field.views().size(); ++v) {
    const double share =
        ShareWithinOnePixel(maps.disparity_px[v], truth_field.views()[v].disparity);
    std::printf("view %zu: %.1f %% within 1 px\n", v, 100 * share);
    EXPECT_GE(share, 0.85) << "view " << v;
  }
  const CameraField field = WithMaps(truth_field, maps);
  for (const double u : {2.5, 4.5, 6.5}) {
    const PinholeCamera camera = field.Rayset().IdealCamera(u, 0.5);
    ImageF color, depth;
    scene.Render(camera, &color, &depth);
    const ImageU8 truth = U8FromUnit(color);
    const double linear = Psnr(field, camera, truth, FieldMethod::kLinear);
    const double colour = Psnr(field, camera, truth, FieldMethod::kColorMatching);
    const double combined = Psnr(field, camera, truth, FieldMethod::kCombined);
    const double with_truth = Psnr(truth_field, camera, truth, FieldMethod::kCombined);
    std::printf("u = %.1f: linear %.2f, colour %.2f, combined %.2f dB (%.2f with exact maps)\n", u,
                linear, colour, combined, with_truth);
    EXPECT_GE(combined, linear + 6) << "u = " << u;
    EXPECT_GE(combined, colour + 2) << "u = " << u;
  }
}

TEST(FieldDisparities, ViewsWithoutTextureAreAnError) {
  std::vector<PinholeCamera> cameras = PlanarGridCameras(2, 2, 0.5, SyntheticFieldIntrinsics(160));
  std::vector<ImageF> flat(cameras.size(), ImageF(160, 120, 3, 0.5f));
  const CameraField field(cameras, flat, {}, std::nullopt,
                          std::vector<std::optional<std::array<int, 2>>>(cameras.size()));
  try {
    ComputeFieldDisparities(field, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too little texture"), std::string::npos) << e.what();
  }
  // With the range given, the matching runs (and finds what it can).
  FieldDisparityOptions given;
  given.auto_min_disparity = given.auto_max_disparity = false;
  given.multiview.cost.min_disparity = 0;
  given.multiview.cost.max_disparity = 15;
  EXPECT_NO_THROW(ComputeFieldDisparities(field, given));
}

}  // namespace
}  // namespace rayset::render

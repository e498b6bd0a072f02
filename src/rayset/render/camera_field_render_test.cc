#include "rayset/render/camera_field_render.h"

#include <cmath>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/core/image_metrics.h"
#include "rayset/render/synthetic_field.h"

namespace rayset::render {
namespace {

// 4×4 cameras 0.5 apart before the layered scene: disparities 5 px (background) to 12 px.
const CameraField& PlanarField() {
  static const CameraField field =
      MakeSyntheticField(SyntheticFieldScene::Layers(),
                         PlanarGridCameras(4, 4, 0.5, SyntheticFieldIntrinsics(160)), true);
  return field;
}

ImageU8 Truth(const SyntheticFieldScene& scene, const PinholeCamera& camera) {
  ImageF color, depth;
  scene.Render(camera, &color, &depth);
  return U8FromUnit(color);
}

// PSNR over the pixels where `mask` (holes, no data) is 0.
double PsnrOutside(const ImageU8& a, const ImageU8& b, const ImageU8& mask) {
  ImageU8 outside(mask.width(), mask.height(), 1);
  for (int y = 0; y < mask.height(); ++y)
    for (int x = 0; x < mask.width(); ++x) outside.at(x, y) = mask.at(x, y) == 0;
  return ImagePsnrDb(a, b, &outside);
}

double Psnr(const CameraField& field, const PinholeCamera& camera, const ImageU8& truth,
            FieldRenderOptions options) {
  return ImagePsnrDb(U8FromUnit(RenderCameraField(field, camera, options).color), truth);
}

double BestDrlfPsnr(const CameraField& field, const PinholeCamera& camera, const ImageU8& truth) {
  FieldRenderOptions options;
  options.method = FieldMethod::kDrlf;
  double best = 0;
  for (double disparity = 4; disparity <= 13; disparity += 0.5) {
    options.drlf.focal_depth = field.focal_px() * field.baseline() / disparity;
    best = std::max(best, Psnr(field, camera, truth, options));
  }
  return best;
}

TEST(CameraFieldRender, ReproducesAReferenceViewFromItsOwnPosition) {
  const CameraField& field = PlanarField();
  const FieldView& view = field.view(1, 2);
  const ImageU8 reference = U8FromUnit(view.color);
  for (FieldMethod method : {FieldMethod::kLinear, FieldMethod::kColorMatching,
                             FieldMethod::kDisparitySearch, FieldMethod::kCombined}) {
    FieldRenderOptions options;
    options.method = method;
    EXPECT_GT(Psnr(field, view.camera, reference, options), 45) << ToString(method);
  }
}

TEST(CameraFieldRender, HeldOutViewOrdering) {
  const CameraField& field = PlanarField();
  const SyntheticFieldScene scene = SyntheticFieldScene::Layers();
  const PinholeCamera camera = field.Rayset().IdealCamera(1.5, 1.5);
  const ImageU8 truth = Truth(scene, camera);
  FieldRenderOptions options;
  std::map<FieldMethod, double> psnr;
  for (FieldMethod method : AllFieldMethods()) {
    options.method = method;
    psnr[method] = Psnr(field, camera, truth, options);
  }
  const double drlf = BestDrlfPsnr(field, camera, truth);
  options.method = FieldMethod::kDisparitySearch;
  const FieldRendering disparity = RenderCameraField(field, camera, options);
  const double found = PsnrOutside(U8FromUnit(disparity.color), truth, disparity.holes);
  for (auto [method, value] : psnr) std::printf("%-10s %.2f dB\n", ToString(method), value);
  std::printf("best DRLF %.2f dB, disparity-searching where found %.2f dB\n", drlf, found);
  const double combined = psnr[FieldMethod::kCombined];
  EXPECT_GE(combined, psnr[FieldMethod::kLinear] + 12);
  EXPECT_GE(combined, drlf + 6);
  EXPECT_GE(combined, psnr[FieldMethod::kSweep] + 1);
  EXPECT_GE(found, 35);
}

TEST(CameraFieldRender, CamerasInFrontOfAndBehindTheSurface) {
  const CameraField& field = PlanarField();
  const SyntheticFieldScene scene = SyntheticFieldScene::Layers();
  FieldRenderOptions options;
  for (const double z : {1.0, -1.5}) {
    Isometry3 pose = Isometry3::Identity();
    pose.translation() = Vec3(0.7, 0.8, z);
    // Turned a little and with a longer lens: any orientation and focal length.
    pose.linear() = Eigen::AngleAxisd(0.05, Vec3::UnitY()).toRotationMatrix();
    Intrinsics k = SyntheticFieldIntrinsics(160);
    k.fx = k.fy = 150;
    const PinholeCamera camera(k, pose);
    const FieldRendering rendering = RenderCameraField(field, camera, options);
    const double psnr =
        PsnrOutside(U8FromUnit(rendering.color), Truth(scene, camera), rendering.no_data);
    // In front the view magnifies the references (resampling blur), so the bound is lower than
    // for in-between views.
    EXPECT_GT(psnr, 30) << "z = " << z;
    // Behind the surface the outer rays cross it outside the grid: no data there, not a crash.
    std::int64_t no_data = 0;
    for (int y = 0; y < k.height; ++y)
      for (int x = 0; x < k.width; ++x) no_data += rendering.no_data.at(x, y);
    if (z < 0) {
      EXPECT_GT(no_data, 0);
    }
  }
}

TEST(CameraFieldRender, RaysLeavingTheFieldAreNoData) {
  const CameraField& field = PlanarField();
  Isometry3 pose = Isometry3::Identity();
  pose.translation() = Vec3(20, 0, 0);
  FieldRenderOptions options;
  for (FieldMethod method : AllFieldMethods()) {
    options.method = method;
    const FieldRendering rendering =
        RenderCameraField(field, PinholeCamera(SyntheticFieldIntrinsics(160), pose), options);
    EXPECT_EQ(rendering.no_data.at(0, 0), 1) << ToString(method);
    EXPECT_EQ(rendering.no_data.at(159, 119), 1) << ToString(method);
    EXPECT_EQ(rendering.color.at(80, 60, 1), 0.f) << ToString(method);
  }
}

TEST(CameraFieldRender, DisparityMethodsNeedMapsAndHolesAreGreen) {
  const CameraField no_maps =
      MakeSyntheticField(SyntheticFieldScene::Layers(),
                         PlanarGridCameras(2, 2, 0.5, SyntheticFieldIntrinsics(160)), false);
  const PinholeCamera camera = no_maps.Rayset().IdealCamera(0.5, 0.5);
  FieldRenderOptions options;
  EXPECT_THROW(RenderCameraField(no_maps, camera, options), InputError);
  options.method = FieldMethod::kColorMatching;
  EXPECT_NO_THROW(RenderCameraField(no_maps, camera, options));

  // Near the field's corner every reference lies to one side of the ray, and a few rays meet
  // only occlusion boundaries in all of them: holes, green in the debug picture.
  options.method = FieldMethod::kDisparitySearch;
  const FieldRendering rendering =
      RenderCameraField(PlanarField(), PlanarField().Rayset().IdealCamera(0.1, 0.1), options);
  const ImageU8 debug = FieldDebugImage(rendering);
  std::int64_t holes = 0;
  for (int y = 0; y < debug.height(); ++y)
    for (int x = 0; x < debug.width(); ++x) {
      if (!rendering.holes.at(x, y)) continue;
      ++holes;
      EXPECT_EQ(debug.at(x, y, 1), 255);
      EXPECT_EQ(debug.at(x, y, 0), 0);
    }
  // Holes there are (else the colour check above checked nothing), but only along occlusion
  // boundaries: under 2% of the image.
  EXPECT_GT(holes, 0);
  EXPECT_LT(holes, 160 * 120 / 50);
}

TEST(CameraFieldRender, CylindricalInwardFieldOrdering) {
  // 9 × 2 cameras over 80° around a textured sphere, radius 4, 10° apart; the held-out view
  // sits in the middle of a cell.
  const SyntheticFieldScene scene = SyntheticFieldScene::Object();
  const double arc = 80 * std::numbers::pi / 180;
  const CameraField field = MakeSyntheticField(
      scene, CylinderGridCameras(9, 2, 4.0, arc, 0.5, true, SyntheticFieldIntrinsics(160)), true);
  ASSERT_EQ(field.surface().kind(), "cylinder");
  const PinholeCamera camera = field.Rayset().IdealCamera(4.5, 0.5);
  const ImageU8 truth = Truth(scene, camera);
  FieldRenderOptions options;
  options.method = FieldMethod::kLinear;
  const double linear = Psnr(field, camera, truth, options);
  options.method = FieldMethod::kCombined;
  const double combined = Psnr(field, camera, truth, options);
  std::printf("cylinder: linear %.2f dB, combined %.2f dB\n", linear, combined);
  EXPECT_GE(combined, linear + 6);
  EXPECT_GE(combined, 30);
}

}  // namespace
}  // namespace rayset::render

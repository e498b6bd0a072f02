#include "rayset/video/moved_pixels.h"

#include <cstdio>

#include <gtest/gtest.h>

#include "rayset/core/image_metrics.h"
#include "rayset/render/camera_field_render.h"
#include "rayset/render/synthetic_field.h"

namespace rayset::video {
namespace {

// A 3x3 field of the layered test scene, and the same with a small sphere come into view
// between the layers (its depth inside the range the layers span).
struct TwoSteps {
  render::CameraField before, after;
  PinholeCamera camera;  // in the middle of a cell
};

TwoSteps MakeTwoSteps() {
  const Intrinsics k = render::SyntheticFieldIntrinsics(96);
  const std::vector<PinholeCamera> cameras = render::PlanarGridCameras(3, 3, 0.3, k);
  render::SyntheticFieldScene moved = render::SyntheticFieldScene::Layers();
  moved.AddSphere(Vec3(1.2, 0.9, 9), 0.35, 3, 11);
  Isometry3 pose = Isometry3::Identity();
  pose.translation() = Vec3(0.15, 0.15, 0);
  return {render::MakeSyntheticField(render::SyntheticFieldScene::Layers(), cameras, true),
          render::MakeSyntheticField(moved, cameras, true), PinholeCamera(k, pose)};
}

TEST(MovedPixels, RedrawingOnlyThemGivesTheFullRendering) {
  const TwoSteps steps = MakeTwoSteps();
  render::FieldRenderOptions options;
  const render::FieldRendering previous =
      render::RenderCameraField(steps.before, steps.camera, options);
  const render::FieldRendering full = render::RenderCameraField(steps.after, steps.camera, options);
  const ImageU8 redraw = PixelsToRedraw(steps.before, steps.after, steps.camera,
                                        render::ResolveDisparityRange(steps.after, options));
  const double fraction = RedrawFraction(redraw);
  std::printf("pixels to redraw: %.1f%%\n", 100 * fraction);
  EXPECT_GT(fraction, 0.005);
  EXPECT_LT(fraction, 0.4);
  const render::FieldRendering partial =
      render::RenderCameraFieldWhere(steps.after, steps.camera, options, redraw, previous);
  const ImageU8 a = render::U8FromUnit(partial.color), b = render::U8FromUnit(full.color);
  int differ = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      for (int c = 0; c < 3; ++c) differ += a.at(x, y, c) != b.at(x, y, c);
  EXPECT_LE(differ, a.width() * a.height() * 3 / 1000) << "of " << a.width() * a.height() * 3;
  EXPECT_GT(ImagePsnrDb(a, b), 50);
  // And the sphere did change the picture: the previous frame is not the answer.
  EXPECT_LT(ImagePsnrDb(render::U8FromUnit(previous.color), b), 40);
}

TEST(MovedPixels, AllOrNothingRedrawn) {
  const TwoSteps steps = MakeTwoSteps();
  render::FieldRenderOptions options;
  const render::FieldRendering previous =
      render::RenderCameraField(steps.before, steps.camera, options);
  const render::FieldRendering full = render::RenderCameraField(steps.after, steps.camera, options);
  const int w = steps.camera.width(), h = steps.camera.height();
  const render::FieldRendering all = render::RenderCameraFieldWhere(
      steps.after, steps.camera, options, ImageU8(w, h, 1, 1), previous);
  const render::FieldRendering none = render::RenderCameraFieldWhere(
      steps.after, steps.camera, options, ImageU8(w, h, 1, 0), previous);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        ASSERT_EQ(all.color.at(x, y, c), full.color.at(x, y, c)) << x << "," << y;
        ASSERT_EQ(none.color.at(x, y, c), previous.color.at(x, y, c)) << x << "," << y;
      }
  // The same field at two steps: nothing to redraw.
  EXPECT_EQ(RedrawFraction(PixelsToRedraw(steps.after, steps.after, steps.camera,
                                          render::ResolveDisparityRange(steps.after, options))),
            0);
}

}  // namespace
}  // namespace rayset::video

#include "rayset/render/field_rays.h"

#include <algorithm>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "rayset/core/image_metrics.h"
#include "rayset/render/camera_field_render.h"
#include "rayset/render/synthetic_field.h"

namespace rayset::render {
namespace {

std::int64_t NoDataPixels(const FieldRendering& rendering) {
  std::int64_t count = 0;
  for (int y = 0; y < rendering.no_data.height(); ++y)
    for (int x = 0; x < rendering.no_data.width(); ++x) count += rendering.no_data.at(x, y);
  return count;
}

// Grid positions on the border of a columns × rows field: the four corners (reference cameras),
// the middle of every border between two cameras and a reference camera inside a border, each
// with the unit vector that points out of the field there.
struct BorderPosition {
  double u, v, out_u, out_v;
};
std::vector<BorderPosition> BorderPositions(int columns, int rows) {
  const double right = columns - 1, bottom = rows - 1;
  return {
      {0, 0, -1, -1},
      {right, 0, 1, -1},
      {0, bottom, -1, 1},
      {right, bottom, 1, 1},
      {0.5, 0, 0, -1},
      {right - 0.5, bottom, 0, 1},
      {0, 0.5 * bottom, -1, 0},
      {right, 0.5 * bottom, 1, 0},
      {1, 0, 0, -1},
  };
}

// A virtual camera whose centre lies on the field's border (halfway between two cameras, at a
// corner) sends every ray through one point of the border; a hair outside (1e-9 of a cell) it
// must render as it does there, with every method and without a pixel of "no data": as well as
// a camera a hair inside, against the exact truth.
void ExpectBordersRenderAsInside(const CameraField& field, const SyntheticFieldScene& scene,
                                 const std::vector<BorderPosition>& positions) {
  const raysets::CameraFieldRayset rayset = field.Rayset();
  for (const BorderPosition& p : positions) {
    const PinholeCamera inside = rayset.IdealCamera(p.u - 1e-6 * p.out_u, p.v - 1e-6 * p.out_v);
    ImageF truth_color, truth_depth;
    scene.Render(inside, &truth_color, &truth_depth);
    const ImageU8 truth = U8FromUnit(truth_color);
    for (const double hair : {0.0, 1e-9}) {
      const PinholeCamera camera = rayset.IdealCamera(p.u + hair * p.out_u, p.v + hair * p.out_v);
      for (FieldMethod method : AllFieldMethods()) {
        const std::string where =
            fmt::format("{} at ({}, {}) + {} outward", ToString(method), p.u, p.v, hair);
        FieldRenderOptions options;
        options.method = method;
        const FieldRendering rendering = RenderCameraField(field, camera, options);
        const FieldRendering rendering_inside = RenderCameraField(field, inside, options);
        if (method != FieldMethod::kDrlf) {
          EXPECT_EQ(NoDataPixels(rendering), 0) << where;
        } else {
          // DRLF has no data where its focal surface projects outside the images of all the
          // references with weight; a hair inside, references of weight 1e-6 fill some of them.
          const std::int64_t pixels = std::int64_t(camera.width()) * camera.height();
          EXPECT_LE(NoDataPixels(rendering),
                    std::max(NoDataPixels(rendering_inside), pixels * 15 / 1000))
              << where;
        }
        // No worse than a hair inside: the methods without depth are poor between cameras this
        // far apart (15–22 dB) and jump where a reference's weight reaches 0, so the bound is
        // on the error against the truth, not on the difference of the two renderings; at a
        // reference camera both agree with the truth but for rounding (above 50 dB).
        const double psnr = ImagePsnrDb(U8FromUnit(rendering.color), truth);
        const double psnr_inside = ImagePsnrDb(U8FromUnit(rendering_inside.color), truth);
        EXPECT_GE(std::min(psnr, 50.0), std::min(psnr_inside, 50.0) - 0.5) << where;
        if (method == FieldMethod::kCombined || method == FieldMethod::kDisparitySearch) {
          EXPECT_GT(psnr, 30) << where;
        }
      }
    }
  }
}

TEST(FieldRays, CamerasOnAPlanarFieldsBorderRenderAsInside) {
  const SyntheticFieldScene scene = SyntheticFieldScene::Layers();
  const CameraField field =
      MakeSyntheticField(scene, PlanarGridCameras(3, 3, 0.5, SyntheticFieldIntrinsics(96)), true);
  ExpectBordersRenderAsInside(field, scene, BorderPositions(3, 3));
}

TEST(FieldRays, CamerasOnACylindricalFieldsBorderRenderAsInside) {
  // 5 × 2 inward cameras 10° apart, radius 4, round the textured sphere.
  const SyntheticFieldScene scene = SyntheticFieldScene::Object();
  const CameraField field =
      MakeSyntheticField(scene,
                         CylinderGridCameras(5, 2, 4.0, 40 * std::numbers::pi / 180, 0.5, true,
                                             SyntheticFieldIntrinsics(96)),
                         true);
  ASSERT_EQ(field.surface().kind(), "cylinder");
  ExpectBordersRenderAsInside(field, scene, BorderPositions(5, 2));
}

// Beyond the tolerance the rays cross outside the grid: no data, as before.
TEST(FieldRays, ACameraClearlyOutsideHasNoData) {
  const CameraField field =
      MakeSyntheticField(SyntheticFieldScene::Layers(),
                         PlanarGridCameras(3, 3, 0.5, SyntheticFieldIntrinsics(96)), true);
  const PinholeCamera camera = field.Rayset().IdealCamera(1, -0.01);
  const FieldRayBuilder builder(field, camera);
  for (int y = 0; y < builder.height(); ++y) {
    const FieldRay* rays = builder.Row(y);
    for (int x = 0; x < builder.width(); ++x) ASSERT_FALSE(rays[x].in_field);
  }
}

}  // namespace
}  // namespace rayset::render

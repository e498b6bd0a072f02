#include "rayset/spiral/spiral_render.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rayset/core/io/image_io.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/mesh_io.h"
#include "rayset/scene/tube_mesh.h"
#include "rayset/spiral/shiny_object.h"
#include "rayset/spiral/spiral_build.h"
#include "rayset/spiral/spiral_compress.h"
#include "rayset/spiral/spiral_test_scene.h"

namespace rayset::spiral {
namespace {

class SpiralRenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scene_ = new scene::Scene(testing::MakeTestSphereScene(0.5));
    PhotoRigOptions rig;
    rig.count = 60;
    rig.width = rig.height = 128;
    photos_ = new std::vector<Photo>(RenderPhotosAround(*scene_, rig));
    object_ = new SpiralObject(BuildSpiralObject(
        *scene_, BoxSupportRects(scene_->bounds(), 0.02, 48), *photos_, BuildOptionsK16()));
  }
  static void TearDownTestSuite() {
    delete object_;
    delete photos_;
    delete scene_;
  }

  // Held-out views, between the photos' directions.
  static std::vector<PinholeCamera> Views() {
    Intrinsics intrinsics;
    intrinsics.width = intrinsics.height = 160;
    intrinsics.fx = intrinsics.fy = 300;
    intrinsics.cx = intrinsics.cy = 80;
    std::vector<PinholeCamera> views;
    for (const Vec3& direction :
         {Vec3(0.3, -0.8, 0.5), Vec3(-0.7, -0.2, 0.1), Vec3(0.2, 0.6, -0.7)})
      views.emplace_back(intrinsics,
                         LookAt(2.2 * direction.normalized(), Vec3::Zero(), Vec3::UnitZ()));
    return views;
  }

  static BuildOptions BuildOptionsK16() {
    BuildOptions options;
    options.k = 1.0 / 16;
    return options;
  }

  static scene::Scene* scene_;
  static std::vector<Photo>* photos_;  // 60 photos of 128 × 128 around the sphere
  static SpiralObject* object_;
};
scene::Scene* SpiralRenderTest::scene_ = nullptr;
std::vector<Photo>* SpiralRenderTest::photos_ = nullptr;
SpiralObject* SpiralRenderTest::object_ = nullptr;

TEST_F(SpiralRenderTest, SilhouetteMatchesRayTracedTruth) {
  const SpiralRenderer renderer(*object_);
  for (const PinholeCamera& view : Views()) {
    const scene::RenderedView truth = scene::RenderPinhole(*scene_, view, {});
    ImageU8 rgb, mask;
    renderer.Render(view, {}, &rgb, &mask);
    const TruthComparison c =
        CompareWithTruth(rgb, mask, LinearToSrgb8(truth.color), truth.object_id);
    // The layered depth images' pitch is about 2 cm, 2.7 pixels of these views: a layer widened
    // into a box of a pitch would grow the outline (about 230 pixels long) by a pixel or two all
    // round; the surface between the layers misses or adds a few pixels in all.
    EXPECT_GT(c.iou, 0.99);
    EXPECT_LT(c.render_only_px + c.truth_only_px, 25) << c.render_only_px << " " << c.truth_only_px;
  }
}

// A knotted tube, which no setting was tuned on: thin parts and long outlines. Matte, so that
// highlights (sampled by the spiral's directions) do not hide what the outline costs.
TEST(SpiralRenderKnotTest, OutlinesOfAnUnseenKnotMatchTheTruth) {
  const std::string path = ::testing::TempDir() + "/figure_eight_knot.obj";
  scene::WriteObjMesh(path, scene::MakeKnotTube("figure-eight"));
  const scene::Scene knot = MakeMeshObjectScene(path, 'y', MatteMaterial());
  std::remove(path.c_str());
  PhotoRigOptions rig;
  rig.count = 40;
  rig.width = rig.height = 128;
  BuildOptions options;
  options.k = 1.0 / 8;
  const SpiralObject object = BuildSpiralObject(knot, BoxSupportRects(knot.bounds(), 0.02, 128),
                                                RenderPhotosAround(knot, rig), options);
  const SpiralRenderer renderer(object);
  for (const PinholeCamera& view : HeldOutCameras(knot.bounds(), 3, 200)) {
    const scene::RenderedView truth = scene::RenderPinhole(knot, view, {});
    ImageU8 rgb, mask;
    renderer.Render(view, {}, &rgb, &mask);
    const TruthComparison c =
        CompareWithTruth(rgb, mask, LinearToSrgb8(truth.color), truth.object_id);
    // An outline about 900 pixels long, 1 cm of the tube's 12 cm width a pixel; layers widened
    // into boxes gave an IoU of 0.91 here and a PSNR over both masks of 17 dB.
    EXPECT_GE(c.iou, 0.99);
    EXPECT_GE(c.union_psnr_db, 25) << "over the truth's object pixels " << c.truth_psnr_db;
  }
}

TEST_F(SpiralRenderTest, ViewDependentPartAddsHighlights) {
  const SpiralRenderer renderer(*object_);
  SpiralRenderOptions vi_only;
  vi_only.view_dependent = false;
  for (const PinholeCamera& view : Views()) {
    const scene::RenderedView truth = scene::RenderPinhole(*scene_, view, {});
    const ImageU8 truth_rgb = LinearToSrgb8(truth.color);
    ImageU8 full, diffuse;
    renderer.Render(view, {}, &full);
    renderer.Render(view, vi_only, &diffuse);
    const double psnr_full = ObjectPsnr(full, truth_rgb, truth.object_id);
    const double psnr_vi = ObjectPsnr(diffuse, truth_rgb, truth.object_id);
    EXPECT_GT(psnr_full, psnr_vi + 1.0) << "full " << psnr_full << " vi-only " << psnr_vi;
    EXPECT_GT(psnr_full, 26.0);
  }
}

TEST_F(SpiralRenderTest, PerspectiveLayeredDepthImagesRenderLikeParallelOnes) {
  // Centres 4 m in front of the faces: rays within 7° of the normal. Nearer centres spread the
  // rays and coarsen the sampling far from the faces' centres (2 m: about 2 dB lower).
  std::vector<SupportRect> rects = BoxSupportRects(scene_->bounds(), 0.02, 48);
  SetPerspectiveCentres(4.0, &rects);
  const SpiralObject perspective = BuildSpiralObject(*scene_, rects, *photos_, BuildOptionsK16());
  const SpiralRenderer renderer(perspective), parallel(*object_);
  for (const PinholeCamera& view : Views()) {
    const scene::RenderedView truth = scene::RenderPinhole(*scene_, view, {});
    const ImageU8 truth_rgb = LinearToSrgb8(truth.color);
    ImageU8 rgb, mask, parallel_rgb;
    renderer.Render(view, {}, &rgb, &mask);
    parallel.Render(view, {}, &parallel_rgb);
    EXPECT_GT(CompareWithTruth(rgb, mask, truth_rgb, truth.object_id).iou, 0.99);
    const double psnr = ObjectPsnr(rgb, truth_rgb, truth.object_id);
    EXPECT_GT(psnr, ObjectPsnr(parallel_rgb, truth_rgb, truth.object_id) - 1.0);
  }
}

TEST_F(SpiralRenderTest, CompressedImagesRenderCloseToUncompressed) {
  SpiralObject palette = *object_, vq = *object_;
  CompressionOptions options;
  options.max_training_vectors = 20000;
  options.iterations = 10;
  std::int64_t pixels = 0, blocks = 0;
  for (const SpiralTextureData& texture : object_->textures) {
    for (const ImageU8& image : texture.vd) {
      pixels += std::int64_t(image.width()) * image.height();
      blocks += std::int64_t((image.width() + 1) / 2) * ((image.height() + 1) / 2);
    }
  }
  for (SpiralObject* compressed : {&palette, &vq}) {
    for (SpiralTextureData& texture : compressed->textures) {
      texture.code = compressed == &palette ? EncodePalette(texture.vd, options)
                                            : EncodeVq(texture.vd, options);
      std::vector<int> widths, heights;
      for (const ImageU8& image : texture.vd) {
        widths.push_back(image.width());
        heights.push_back(image.height());
      }
      texture.vd = Decode(texture.code, widths, heights);
    }
  }
  // One byte per pixel or per 2 × 2 block, plus a codebook of 256 entries per texture.
  const std::int64_t textures = std::int64_t(object_->textures.size());
  EXPECT_EQ(object_->ViewDependentBytes(), 3 * pixels);
  EXPECT_EQ(palette.ViewDependentBytes(), pixels + textures * 256 * 3);
  EXPECT_EQ(vq.ViewDependentBytes(), blocks + textures * 256 * 12);
  const PinholeCamera view = Views()[0];
  const scene::RenderedView truth = scene::RenderPinhole(*scene_, view, {});
  const ImageU8 truth_rgb = LinearToSrgb8(truth.color);
  ImageU8 raw_rgb, palette_rgb, vq_rgb;
  SpiralRenderer(*object_).Render(view, {}, &raw_rgb);
  SpiralRenderer(palette).Render(view, {}, &palette_rgb);
  SpiralRenderer(vq).Render(view, {}, &vq_rgb);
  const double raw = ObjectPsnr(raw_rgb, truth_rgb, truth.object_id);
  EXPECT_GT(ObjectPsnr(palette_rgb, truth_rgb, truth.object_id), raw - 1.0);
  EXPECT_GT(ObjectPsnr(vq_rgb, truth_rgb, truth.object_id), raw - 3.0);
}

}  // namespace
}  // namespace rayset::spiral

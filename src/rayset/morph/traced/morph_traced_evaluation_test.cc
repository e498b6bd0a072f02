// Evaluation against ray-traced truth (issue 8): on a rendered scene whose visibility changes
// between the views, the layer-based morph with regions from the known geometry must beat the
// feature-based morph by >= 2 dB PSNR and the cross-dissolve by >= 6 dB against the rendered
// in-between view, without ghosting where a surface is visible in one view only.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "rayset/morph/morph_evaluation.h"
#include "rayset/morph/traced/morph_traced_scene.h"
#include "rayset/scene/camera_render.h"

namespace rayset::morph {
namespace {

// The small version of the scene (160x120, 2x2 rays per pixel), built once for all tests.
class MorphTracedEvaluationTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    TracedMorphSceneOptions options;
    options.width = 160;
    options.height = 120;
    options.supersampling = 2;
    traced_ = new MorphTracedScene(MakeTracedMorphScene(options));
    morph_ = new LayerMorph(traced_->a, traced_->b, traced_->regions);
  }
  static void TearDownTestSuite() {
    delete morph_;
    delete traced_;
  }
  static MorphTracedScene* traced_;
  static LayerMorph* morph_;
};
MorphTracedScene* MorphTracedEvaluationTest::traced_ = nullptr;
LayerMorph* MorphTracedEvaluationTest::morph_ = nullptr;

// The regions made from the geometry say which surface each pixel of A shows; the ray tracer
// says it independently.
TEST_F(MorphTracedEvaluationTest, RegionsFromGeometryAgreeWithTheRayTracer) {
  const MorphTracedScene& traced = *traced_;
  const LayerMorph& morph = *morph_;
  std::vector<std::string> object_of_region;
  for (const MorphLayer& layer : traced.regions.layers)
    for (const MorphRegion& region : layer.regions)
      object_of_region.push_back(region.name.substr(0, region.name.find(" face")));
  for (double t : {0.0, 0.5, 1.0}) {
    const ImageI32 labels = morph.RegionsAt(t);
    const scene::RenderedView view =
        scene::RenderPinhole(traced.scene, traced.CameraAt(t), scene::ShadingOptions{});
    int agree = 0;
    for (int y = 0; y < labels.height(); ++y) {
      for (int x = 0; x < labels.width(); ++x) {
        const int region = labels.at(x, y), object = view.object_id.at(x, y);
        agree += region >= 0 && object >= 0 &&
                 object_of_region[region] == traced.scene.objects()[object].name;
      }
    }
    const int pixels = labels.width() * labels.height();
    std::printf("t = %.1f: regions and ray tracer differ at %d of %d pixels\n", t, pixels - agree,
                pixels);
    EXPECT_GE(agree, 0.999 * pixels) << "t = " << t;
  }
}

TEST_F(MorphTracedEvaluationTest, LayerBasedBeatsFeatureBasedAndCrossDissolve) {
  const MorphTracedScene& traced = *traced_;
  const LayerMorph& morph = *morph_;
  for (double t : {0.5, 0.25}) {
    const std::vector<MorphMethodResult> results = EvaluateMorphMethods(
        morph, traced.a, traced.b, t, traced.RenderAt(t), traced.OneViewOnlyMask(t));
    const MorphMethodResult &layer = results[0], &feature = results[1], &dissolve = results[2];
    for (const MorphMethodResult& result : results)
      std::printf("t = %.2f %-9s %6.2f dB, one view only %6.2f dB\n", t, result.method.c_str(),
                  result.psnr_db, result.psnr_one_view_only_db);
    EXPECT_GE(layer.psnr_db, feature.psnr_db + 2) << "t = " << t;
    EXPECT_GE(layer.psnr_db, dissolve.psnr_db + 6) << "t = " << t;
    // Ghosting: where a surface shows in one view only, the layer-based morph takes it from the
    // reference that shows it; the others blend in what covers it in the other reference.
    EXPECT_GE(layer.psnr_one_view_only_db, feature.psnr_one_view_only_db + 6) << "t = " << t;
    EXPECT_GE(layer.psnr_one_view_only_db, dissolve.psnr_one_view_only_db + 6) << "t = " << t;
  }
}

}  // namespace
}  // namespace rayset::morph

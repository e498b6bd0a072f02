#include "rayset/render/light_slab_renderer.h"

#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/edit/light_slab_filters.h"
#include "rayset/render/light_slab_layout.h"

namespace rayset::render {
namespace {

// A small slab: 5×5 cameras over 0.4 m, 48×48 focal-plane samples over 2 m, 2 m apart.
LightSlabLayout SmallLayout() {
  LightSlabLayout layout;
  layout.focal_center = Vec3(0, 0, 1);
  layout.distance_m = 2;
  layout.uv_size_m = 0.4;
  layout.st_size_m = 2;
  layout.uv_samples = 5;
  layout.st_samples = 48;
  return layout;
}

// Fills a store with colour = colour_of(u) for every sample (and depth when given).
AttributeStore Sample(const raysets::LightSlab& slab,
                      const std::function<Vec3(const Params&)>& colour_of,
                      const std::function<float(const Params&)>& depth_of = nullptr) {
  const Lattice& lattice = slab.lattice();
  AttributeStore store(lattice.size());
  AttributeChannel& color = store.Add(channel::kColor, 3);
  AttributeChannel* depth = depth_of ? &store.Add(channel::kDepth, 1) : nullptr;
  for (std::int64_t i = 0; i < lattice.size(); ++i) {
    const Params u = lattice.ParamsAt(i);
    const Vec3 c = colour_of(u);
    for (int k = 0; k < 3; ++k) color.at(i)[k] = float(c[k]);
    if (depth) depth->at(i)[0] = depth_of(u);
  }
  return store;
}

// An affine function of the ray's parameters, which quadrilinear interpolation reproduces.
Vec3 Affine(const Params& p) {
  return {0.5 + 0.3 * p[0] - 0.2 * p[1] + 0.1 * p[2], 0.4 + 0.15 * p[3] - 0.4 * p[0],
          0.2 + 0.05 * p[2] + 0.07 * p[3] + p[1]};
}

// The centre camera moved by a fraction of a camera step on the UV plane, between samples.
PinholeCamera BetweenSamples(const raysets::LightSlab& slab, int w, int h, double du_steps,
                             double dv_steps) {
  const PinholeCamera centre = SlabCentreCamera(slab, w, h);
  Isometry3 pose = centre.world_from_cam();
  pose.translation() += du_steps * slab.lattice().axis(0).step * slab.uv_plane().a_axis +
                        dv_steps * slab.lattice().axis(1).step * slab.uv_plane().b_axis;
  return PinholeCamera(centre.intrinsics(), pose);
}

// Calls check(x, y, params) for the pixels whose ray's parameters lie inside the sampled
// region (minus `margin` samples on the focal plane).
void ForCoveredPixels(const raysets::LightSlab& slab, const PinholeCamera& camera, double margin,
                      const std::function<void(int, int, const Params&)>& check) {
  const Lattice& lattice = slab.lattice();
  for (int y = 0; y < camera.height(); ++y)
    for (int x = 0; x < camera.width(); ++x) {
      const std::optional<Params> p = slab.Reverse(camera.PixelRay(x + 0.5, y + 0.5));
      if (!p) continue;
      const Params ci = lattice.ContinuousIndex(*p);
      bool inside = true;
      for (int d = 0; d < 4; ++d) {
        const double m = d < 2 ? 0 : margin;
        inside = inside && ci[d] >= m && ci[d] <= lattice.axis(d).count - 1 - m;
      }
      if (inside) check(x, y, *p);
    }
}

TEST(LightSlabRendererTest, QuadrilinearReproducesAffineAttributes) {
  const raysets::LightSlab slab = MakeLightSlab(SmallLayout());
  const LightSlabRenderer renderer(slab, Sample(slab, Affine));
  const PinholeCamera camera = BetweenSamples(slab, 64, 48, 0.37, -0.21);
  const BackwardRendering image = renderer.Render(camera, {});
  int checked = 0;
  ForCoveredPixels(slab, camera, 0, [&](int x, int y, const Params& p) {
    const Vec3 expected = Affine(p);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(image.color.at(x, y, k), expected[k], 2e-5);
    ++checked;
  });
  EXPECT_GT(checked, 64 * 48 / 2);
  EXPECT_GE(image.covered_pixels, checked);
}

TEST(LightSlabRendererTest, NearestAndBilinearStStayWithinHalfAStep) {
  const raysets::LightSlab slab = MakeLightSlab(SmallLayout());
  const LightSlabRenderer renderer(slab, Sample(slab, Affine));
  const PinholeCamera camera = BetweenSamples(slab, 64, 48, 0.37, -0.21);
  LightSlabRenderOptions nearest, bilinear;
  nearest.interpolation = SlabInterpolation::kNearest;
  bilinear.interpolation = SlabInterpolation::kBilinearSt;
  const ImageF a = renderer.Render(camera, nearest).color;
  const ImageF b = renderer.Render(camera, bilinear).color;
  const double uv_step = slab.lattice().axis(0).step, st_step = slab.lattice().axis(2).step;
  // |∂c/∂u| <= 0.4, |∂c/∂v| <= 1, |∂c/∂s| <= 0.1, |∂c/∂t| <= 0.15 for every channel.
  const double uv_bound = 0.5 * uv_step * (0.4 + 1.0) + 1e-5;
  const double st_bound = 0.5 * st_step * (0.1 + 0.15);
  ForCoveredPixels(slab, camera, 0, [&](int x, int y, const Params& p) {
    const Vec3 expected = Affine(p);
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(std::abs(a.at(x, y, k) - expected[k]), uv_bound + st_bound);
      EXPECT_LE(std::abs(b.at(x, y, k) - expected[k]), uv_bound);
    }
  });
}

TEST(LightSlabRendererTest, DistortionFilterMapsParametersBeforeTheLookup) {
  const raysets::LightSlab slab = MakeLightSlab(SmallLayout());
  const LightSlabRenderer renderer(slab, Sample(slab, Affine));
  const PinholeCamera camera = BetweenSamples(slab, 64, 48, 0.1, 0.2);
  LightSlabRenderOptions options;
  options.filter = std::make_shared<edit::RippleFilter>(edit::RippleFilter::Horizontal(0.05, 0.1));
  const BackwardRendering image = renderer.Render(camera, options);
  ForCoveredPixels(slab, camera, 2, [&](int x, int y, const Params& p) {
    const Vec3 expected = Affine((*options.filter)(p));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(image.color.at(x, y, k), expected[k], 2e-5);
  });
}

TEST(LightSlabRendererTest, DrlfFocusedOnTheStPlaneIsQuadrilinear) {
  const LightSlabLayout layout = SmallLayout();
  const raysets::LightSlab slab = MakeLightSlab(layout);
  const LightSlabRenderer renderer(slab, Sample(slab, [](const Params& p) {
                                     return Vec3(std::sin(9 * p[2]) * std::cos(7 * p[3]) + p[0],
                                                 0.5 + p[1], p[2] * p[3]);
                                   }));
  const PinholeCamera camera = BetweenSamples(slab, 64, 48, 0.6, 0.3);
  DrlfOptions drlf;
  drlf.focal_depth = layout.distance_m;
  drlf.aperture = 1;
  const ImageF a = renderer.RenderDrlf(camera, drlf, {}).color;
  const ImageF b = renderer.Render(camera, {}).color;
  ForCoveredPixels(slab, camera, 0.5, [&](int x, int y, const Params&) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a.at(x, y, k), b.at(x, y, k), 1e-4);
  });
}

// A textured plane at height H above the UV plane (between the planes, away from the focal
// plane), traced exactly for every sample: depth correction and a DRLF focused on it recover
// the texture where plain quadrilinear interpolation ghosts.
struct PlaneScene {
  LightSlabLayout layout = SmallLayout();
  raysets::LightSlab slab = MakeLightSlab(layout);
  double height = 1.2;
  Vec3 forward = layout.view_direction.normalized();
  Vec3 origin = slab.uv_plane().origin;

  Vec3 Hit(const Ray& ray) const {
    return ray.At((height - forward.dot(ray.origin - origin)) / forward.dot(ray.direction));
  }
  static double Texture(const Vec3& p) {
    return 0.5 + 0.4 * std::sin(25 * p.x()) * std::cos(21 * p.z());
  }
  AttributeStore Store() const {
    return Sample(
        slab, [&](const Params& u) { return Vec3::Constant(Texture(Hit(slab.Support(u)))); },
        [&](const Params& u) {
          const Ray ray = slab.Support(u);
          return float((Hit(ray) - ray.origin).norm());
        });
  }
};

double MeanError(const ImageF& image, const PlaneScene& scene, const PinholeCamera& camera) {
  double sum = 0;
  int n = 0;
  ForCoveredPixels(scene.slab, camera, 2, [&](int x, int y, const Params&) {
    sum += std::abs(image.at(x, y, 0) -
                    PlaneScene::Texture(scene.Hit(camera.PixelRay(x + 0.5, y + 0.5))));
    ++n;
  });
  EXPECT_GT(n, 100);
  return sum / n;
}

TEST(LightSlabRendererTest, DepthCorrectionRecoversAPlaneOffTheFocalPlane) {
  const PlaneScene scene;
  const LightSlabRenderer renderer(scene.slab, scene.Store());
  ASSERT_TRUE(renderer.has_depth());
  const PinholeCamera camera = BetweenSamples(scene.slab, 64, 48, 0.5, 0.5);
  LightSlabRenderOptions depth;
  depth.interpolation = SlabInterpolation::kDepthCorrected;
  const double plain = MeanError(renderer.Render(camera, {}).color, scene, camera);
  const double corrected = MeanError(renderer.Render(camera, depth).color, scene, camera);
  DrlfOptions drlf;
  drlf.focal_depth = scene.height;
  const double focused = MeanError(renderer.RenderDrlf(camera, drlf, {}).color, scene, camera);
  EXPECT_LT(corrected, 0.5 * plain) << corrected << " vs " << plain;
  EXPECT_LT(focused, 0.5 * plain) << focused << " vs " << plain;
  EXPECT_LT(corrected, 0.03);
}

TEST(LightSlabRendererTest, RaysMissingTheSlabGetTheBackground) {
  const raysets::LightSlab slab = MakeLightSlab(SmallLayout());
  const LightSlabRenderer renderer(slab, Sample(slab, Affine));
  const PinholeCamera forward = SlabCentreCamera(slab, 16, 12);
  Isometry3 pose = forward.world_from_cam();
  pose.linear() = pose.linear() * Eigen::AngleAxisd(M_PI, Vec3::UnitY()).toRotationMatrix();
  LightSlabRenderOptions options;
  options.background_rgb = Vec3(0.1, 0.2, 0.3);
  const BackwardRendering away =
      renderer.Render(PinholeCamera(forward.intrinsics(), pose), options);
  EXPECT_EQ(away.covered_pixels, 0);
  EXPECT_FLOAT_EQ(away.color.at(7, 5, 2), 0.3f);
  EXPECT_EQ(renderer.Render(forward, options).covered_pixels, 16 * 12);
}

TEST(LightSlabRendererTest, RejectsBadInput) {
  const raysets::LightSlab slab = MakeLightSlab(SmallLayout());
  EXPECT_THROW(LightSlabRenderer(slab, AttributeStore(10)), InputError);
  const LightSlabRenderer renderer(slab, Sample(slab, Affine));
  LightSlabRenderOptions depth;
  depth.interpolation = SlabInterpolation::kDepthCorrected;
  EXPECT_THROW(renderer.Render(SlabCentreCamera(slab, 8, 8), depth), InputError);
  LightSlabRenderOptions wide;
  wide.filter = std::make_shared<edit::RippleFilter>("r", 1, 1, 0, 5);
  EXPECT_THROW(renderer.Render(SlabCentreCamera(slab, 8, 8), wide), InputError);
  EXPECT_THROW(ParseSlabInterpolation("cubic"), InputError);
  EXPECT_EQ(ParseSlabInterpolation("bilinear-st"), SlabInterpolation::kBilinearSt);
}

}  // namespace
}  // namespace rayset::render

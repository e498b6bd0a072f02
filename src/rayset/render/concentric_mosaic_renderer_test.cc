#include "rayset/render/concentric_mosaic_renderer.h"

#include <cmath>
#include <functional>
#include <numbers>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/edit/light_slab_filters.h"

namespace rayset::render {
namespace {

ConcentricMosaicLayout SmallLayout() {
  ConcentricMosaicLayout layout;
  layout.center = Vec3(0.5, -1, 1);
  layout.radius_m = 0.5;
  layout.radial_samples = 33;
  layout.angular_samples = 720;
  layout.vertical_samples = 64;
  layout.vertical_fov_deg = 60;
  return layout;
}

AttributeStore Sample(const raysets::ConcentricMosaic& mosaic,
                      const std::function<double(const Params&)>& grey_of) {
  AttributeStore store(mosaic.lattice().size());
  AttributeChannel& color = store.Add(channel::kColor, 3);
  for (std::int64_t i = 0; i < store.num_samples(); ++i) {
    const float g = float(grey_of(mosaic.lattice().ParamsAt(i)));
    color.at(i)[0] = color.at(i)[1] = color.at(i)[2] = g;
  }
  return store;
}

// A level camera at `eye` looking along `theta_rad`, with a vertical field of view inside the
// mosaic's.
PinholeCamera LevelCamera(const Vec3& eye, double theta_rad) {
  Intrinsics in;
  in.width = 48;
  in.height = 32;
  in.fx = in.fy = 40;
  in.cx = 24;
  in.cy = 16;
  return PinholeCamera(in, LookAt(eye, eye + DirectionFromAngles(theta_rad, 0), Vec3::UnitZ()));
}

// Attributes affine in the parameters (r |r|, v) are reproduced at every pixel: the column
// lookup is exact and the interpolation linear in them.
TEST(ConcentricMosaicRendererTest, ReproducesAttributesAffineInSquaredRadiusAndHeight) {
  const raysets::ConcentricMosaic mosaic = MakeConcentricMosaic(SmallLayout());
  const auto affine = [](const Params& u) { return 0.5 + 0.4 * u[0] + 0.004 * u[2]; };
  const ConcentricMosaicRenderer renderer(mosaic, Sample(mosaic, affine));
  for (const Vec3& eye : {Vec3(0.5, -1, 1), Vec3(0.7, -0.8, 1), Vec3(0.3, -1.3, 1)}) {
    const PinholeCamera camera = LevelCamera(eye, 1.1);
    const BackwardRendering image = renderer.Render(camera, {});
    EXPECT_EQ(image.covered_pixels, 48 * 32);
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 48; ++x) {
        const std::optional<Params> u = mosaic.Reverse(camera.PixelRay(x + 0.5, y + 0.5));
        ASSERT_TRUE(u);
        EXPECT_NEAR(image.color.at(x, y, 1), affine(*u), 1e-4) << x << "," << y;
      }
  }
}

// A vertical cylinder of radius W about the centre, striped by height, traced exactly for
// every mosaic ray. From the centre the rendering is exact; from a viewpoint off the centre the
// plain lookup distorts heights, and the constant-depth correction with depth W reduces it.
struct CylinderScene {
  ConcentricMosaicLayout layout = SmallLayout();
  raysets::ConcentricMosaic mosaic = MakeConcentricMosaic(layout);
  double wall_m = 3;

  double Shade(const Ray& ray) const {
    const Vec3 o = ray.origin - layout.center;
    const double a = ray.direction.x() * ray.direction.x() + ray.direction.y() * ray.direction.y();
    const double b = o.x() * ray.direction.x() + o.y() * ray.direction.y();
    const double c = o.x() * o.x() + o.y() * o.y() - wall_m * wall_m;
    const double t = (-b + std::sqrt(b * b - a * c)) / a;
    return 0.5 + 0.4 * std::sin(6 * ray.At(t).z());
  }
  double MeanError(const ConcentricMosaicRenderer& renderer, const PinholeCamera& camera,
                   const MosaicRenderOptions& options) const {
    const BackwardRendering image = renderer.Render(camera, options);
    double sum = 0;
    for (int y = 0; y < camera.height(); ++y)
      for (int x = 0; x < camera.width(); ++x)
        sum += std::abs(image.color.at(x, y, 0) - Shade(camera.PixelRay(x + 0.5, y + 0.5)));
    return sum / (camera.width() * camera.height());
  }
};

TEST(ConcentricMosaicRendererTest, VerticalDistortionAwayFromTheCentre) {
  const CylinderScene scene;
  const ConcentricMosaicRenderer renderer(scene.mosaic, Sample(scene.mosaic, [&](const Params& u) {
                                            return scene.Shade(scene.mosaic.Support(u));
                                          }));
  const double centre = scene.MeanError(renderer, LevelCamera(scene.layout.center, 0.3), {});
  const PinholeCamera off_centre = LevelCamera(scene.layout.center + Vec3(0, 0.45, 0), 1.2);
  const double plain = scene.MeanError(renderer, off_centre, {});
  MosaicRenderOptions corrected;
  corrected.assumed_depth_m = scene.wall_m;
  const double depth = scene.MeanError(renderer, off_centre, corrected);
  EXPECT_LT(centre, 0.02);
  EXPECT_GT(plain, 2 * centre) << plain << " vs " << centre;
  EXPECT_LT(depth, 0.5 * plain) << depth << " vs " << plain;
}

// A distortion filter maps each ray's parameters before the lookup (3.4.1): with attributes
// affine in (r |r|, v) and a filter that ripples v by α, each pixel shows the attribute at the
// filtered parameters of its ray.
TEST(ConcentricMosaicRendererTest, DistortionFilterMapsParametersBeforeTheLookup) {
  const raysets::ConcentricMosaic mosaic = MakeConcentricMosaic(SmallLayout());
  const auto affine = [](const Params& u) { return 0.5 + 0.4 * u[0] + 0.004 * u[2]; };
  const ConcentricMosaicRenderer renderer(mosaic, Sample(mosaic, affine));
  MosaicRenderOptions options;
  const auto ripple = std::make_shared<edit::RippleFilter>("v-by-alpha", 3, 0.05, 2, 1);
  options.filter = ripple;
  const PinholeCamera camera = LevelCamera(Vec3(0.6, -0.9, 1), 1.1);
  const BackwardRendering image = renderer.Render(camera, options);
  const BackwardRendering plain = renderer.Render(camera, {});
  double changed = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 48; ++x) {
      const std::optional<Params> u = mosaic.Reverse(camera.PixelRay(x + 0.5, y + 0.5));
      ASSERT_TRUE(u);
      EXPECT_NEAR(image.color.at(x, y, 1), affine((*ripple)(*u)), 1e-4) << x << "," << y;
      changed += std::abs(image.color.at(x, y, 1) - plain.color.at(x, y, 1));
    }
  EXPECT_GT(changed / (48 * 32), 0.004);
  // A 4D filter does not apply.
  options.filter = std::make_shared<edit::WideObjectAngleFilter>(1);
  EXPECT_THROW(renderer.Render(camera, options), InputError);
}

TEST(ConcentricMosaicRendererTest, RejectsBadInput) {
  const raysets::ConcentricMosaic mosaic = MakeConcentricMosaic(SmallLayout());
  EXPECT_THROW(ConcentricMosaicRenderer(mosaic, AttributeStore(3)), InputError);
  ConcentricMosaicLayout bad = SmallLayout();
  bad.radius_m = 0;
  EXPECT_THROW(MakeConcentricMosaic(bad), InputError);
  MosaicRenderOptions options;
  options.assumed_depth_m = -1;
  const ConcentricMosaicRenderer renderer(mosaic, Sample(mosaic, [](const Params&) { return 0; }));
  EXPECT_THROW(renderer.Render(LevelCamera(Vec3(0.5, -1, 1), 0), options), InputError);
}

}  // namespace
}  // namespace rayset::render

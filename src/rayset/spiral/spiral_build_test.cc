#include "rayset/spiral/spiral_build.h"

#include <cmath>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/spiral/spiral_test_scene.h"

namespace rayset::spiral {
namespace {

class SpiralBuildTest : public ::testing::Test {
 protected:
  // Perspective layered depth images when `centre_distance_m` > 0 (the centre of projection that
  // far in front of each face's centre).
  static SpiralObject BuildSphere(double specular, double k, double centre_distance_m = 0) {
    const scene::Scene scene = testing::MakeTestSphereScene(specular);
    PhotoRigOptions rig;
    rig.count = 40;
    rig.width = rig.height = 96;
    const std::vector<Photo> photos = RenderPhotosAround(scene, rig);
    BuildOptions options;
    options.k = k;
    std::vector<SupportRect> rects = BoxSupportRects(scene.bounds(), 0.02, 24);
    if (centre_distance_m > 0) SetPerspectiveCentres(centre_distance_m, &rects);
    return BuildSpiralObject(scene, rects, photos, options);
  }
};

// The test sphere's tessellation (48 rings of 96 segments) lies within 0.6 mm of the sphere of
// radius 0.5; along a ray that meets the sphere at angle θ to its normal, cos θ = √disc / 0.5,
// that is 0.6 mm / cos θ of depth.
double FacetErrorAlongRay(double disc) { return 6e-4 * 0.5 / std::sqrt(disc); }

TEST_F(SpiralBuildTest, LayeredDepthImagesHoldTheSphereSurface) {
  const SpiralObject object = BuildSphere(0, 1.0 / 8);
  ASSERT_EQ(object.textures.size(), 6u);
  for (const SpiralTextureData& texture : object.textures) {
    const LayeredDepthImage& ldi = texture.ldi;
    const raysets::ParametricPlane& rect = texture.geometry.rectangle();
    const Vec3 inward = -rect.normal();
    int covered = 0;
    for (int y = 0; y < ldi.height; ++y) {
      for (int x = 0; x < ldi.width; ++x) {
        const Vec3 p = rect.At((x + 0.5) / ldi.width, (y + 0.5) / ldi.height);
        // The pixel's ray p + t · inward against the analytic sphere |x| = 0.5.
        const double b = p.dot(inward), c = p.squaredNorm() - 0.25;
        const double disc = b * b - c;
        const std::size_t index = std::size_t(y) * ldi.width + x;
        const int layers = int(ldi.offsets[index + 1] - ldi.offsets[index]);
        // A convex object faces each rectangle once: at most one front-facing layer.
        EXPECT_LE(layers, 1);
        if (disc < -0.01) {
          EXPECT_EQ(layers, 0);
        }
        if (disc > 0.01) {
          ASSERT_EQ(layers, 1) << "pixel " << x << "," << y;
          const double truth = -b - std::sqrt(disc);
          EXPECT_NEAR(ldi.Depth(int(ldi.offsets[index])), truth,
                      ldi.max_depth_m / kDepthCodes + FacetErrorAlongRay(disc));
          ++covered;
        }
      }
    }
    EXPECT_GT(covered, ldi.width * ldi.height / 2);
  }
}

TEST_F(SpiralBuildTest, PerspectiveLayeredDepthImagesHoldTheSphereSurface) {
  const double distance_m = 1.5;
  const SpiralObject object = BuildSphere(0, 1.0 / 4, distance_m);
  for (const SpiralTextureData& texture : object.textures) {
    const LayeredDepthImage& ldi = texture.ldi;
    const raysets::ParametricPlane& rect = texture.geometry.rectangle();
    const Vec3 inward = -rect.normal();
    ASSERT_TRUE(ldi.centre_local.has_value());
    const Vec3 centre = rect.At(0.5, 0.5) - distance_m * inward;
    EXPECT_NEAR(
        (texture.geometry.world_from_local() * *ldi.centre_local + rect.origin - centre).norm(), 0,
        1e-9);
    int covered = 0, layered = 0, missed = 0;
    for (int y = 0; y < ldi.height; ++y) {
      for (int x = 0; x < ldi.width; ++x) {
        // The pixel's ray from the centre through the pixel against the analytic sphere.
        const Vec3 p = rect.At((x + 0.5) / ldi.width, (y + 0.5) / ldi.height);
        const Vec3 d = (p - centre).normalized();
        const double b = p.dot(d), c = p.squaredNorm() - 0.25;
        const double disc = b * b - c;
        const std::size_t index = std::size_t(y) * ldi.width + x;
        const int layers = int(ldi.offsets[index + 1] - ldi.offsets[index]);
        layered += layers > 0;
        if (disc < -0.01) {
          EXPECT_EQ(layers, 0);
        }
        if (disc > 0.01) {
          // A ray through the tessellated sphere's pole can slip between the triangles of its
          // fan (the scene's own intersection misses it); the builder casts another beside it.
          if (layers == 0) {
            ++missed;
            continue;
          }
          EXPECT_EQ(layers, 1) << "pixel " << x << "," << y;
          // Depth below the rectangle's plane, not the distance along the ray.
          const double truth = inward.dot(p + (-b - std::sqrt(disc)) * d - rect.origin);
          EXPECT_NEAR(ldi.Depth(int(ldi.offsets[index])), truth,
                      ldi.max_depth_m / kDepthCodes + FacetErrorAlongRay(disc));
          ++covered;
        }
      }
    }
    EXPECT_EQ(missed, 0);
    // The rays diverge: the sphere covers fewer pixels than in parallel projection (over half).
    EXPECT_GT(covered, ldi.width * ldi.height / 4);
    EXPECT_LT(layered, ldi.width * ldi.height * 3 / 4);
  }
  // A centre of projection behind a rectangle is refused.
  const scene::Scene scene = testing::MakeTestSphereScene(0);
  std::vector<SupportRect> rects = BoxSupportRects(scene.bounds(), 0.02, 24);
  SetPerspectiveCentres(1, &rects);
  rects[2].centre_of_projection = rects[2].rectangle.At(0.5, 0.5) - rects[2].rectangle.normal();
  EXPECT_THROW(CheckEnclosesObject(rects, scene), InputError);
}

TEST_F(SpiralBuildTest, DiffuseObjectHasNoViewDependentPart) {
  // A Lambertian object looks the same from every side: observed − diffuse ≈ 0.
  const SpiralObject object = BuildSphere(0, 1.0 / 8);
  double sum = 0;
  std::int64_t count = 0;
  for (const SpiralTextureData& texture : object.textures)
    for (const ImageU8& image : texture.vd)
      for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < 3 * image.width(); ++x, ++count)
          sum += std::abs(int(image.row(y)[x]) - object.zero_rgb[x % 3]);
  EXPECT_LT(sum / double(count), 2.0);
  // The zero colour is half the mean diffuse colour: the albedo's hue survives.
  EXPECT_GT(object.zero_rgb[0], object.zero_rgb[2]);
}

TEST_F(SpiralBuildTest, ShinyObjectHasHighlightsInTheViewDependentPart) {
  const SpiralObject object = BuildSphere(0.6, 1.0 / 8);
  int brightest = 0;
  for (const SpiralTextureData& texture : object.textures)
    for (const ImageU8& image : texture.vd)
      for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < 3 * image.width(); ++x)
          brightest = std::max(brightest, int(image.row(y)[x]) - object.zero_rgb[x % 3]);
  EXPECT_GT(brightest, 60);
}

TEST(BuildSpiralObject, RejectsBadInput) {
  const scene::Scene scene = testing::MakeTestSphereScene(0);
  const std::vector<SupportRect> rects = BoxSupportRects(scene.bounds(), 0.02, 8);
  PhotoRigOptions rig;
  rig.count = 2;
  rig.width = rig.height = 16;
  const std::vector<Photo> photos = RenderPhotosAround(scene, rig);
  BuildOptions options;
  options.k = 0.3;
  EXPECT_THROW(BuildSpiralObject(scene, rects, photos, options), InputError);
  options.k = 0.25;
  EXPECT_THROW(BuildSpiralObject(scene, rects, {}, options), InputError);
  std::vector<SupportRect> cut = rects;
  cut[2].rectangle.origin -= 0.2 * cut[2].rectangle.normal();
  EXPECT_THROW(BuildSpiralObject(scene, cut, photos, options), InputError);
}

}  // namespace
}  // namespace rayset::spiral

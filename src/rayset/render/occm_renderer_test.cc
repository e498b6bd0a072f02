#include "rayset/render/occm_renderer.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/parallel.h"

namespace rayset::render {
namespace {

using raysets::Occm;
using raysets::OccmCylinder;
using raysets::OccmRayset;

// An analytic object inside the unit cylinder: two spheres, the smaller one in front of the
// larger from some directions, with a colour that varies over the surface (linear RGB).
struct Spheres {
  std::vector<Vec3> centers = {Vec3(0.05, 0, 0.1), Vec3(0.45, 0.35, -0.45)};
  std::vector<double> radii = {0.55, 0.3};

  // Distance to the first hit (+inf: none) and the colour there.
  double Trace(const Ray& ray, Vec3* color) const {
    double best = INFINITY;
    for (std::size_t s = 0; s < centers.size(); ++s) {
      const Vec3 w = ray.origin - centers[s];
      const double b = w.dot(ray.direction), c = w.squaredNorm() - radii[s] * radii[s];
      if (b * b - c < 0) continue;
      const double t = -b - std::sqrt(b * b - c);
      if (t > 0 && t < best) best = t;
    }
    if (std::isfinite(best)) {
      const Vec3 p = ray.At(best);
      *color = Vec3(0.5 + 0.4 * std::sin(6 * p.x()), 0.5 + 0.4 * std::sin(5 * p.y() + 1),
                    0.5 + 0.4 * std::sin(7 * p.z() + 2));
    }
    return best;
  }
};

Occm SampleSpheres(const Spheres& spheres, int depth_bits) {
  OccmCylinder cylinder;
  cylinder.radius_m = 1;
  cylinder.height_m = 2;
  const OccmRayset rayset(cylinder, {128, 400, 128});
  AttributeStore samples(rayset.lattice().size());
  AttributeChannel& color = samples.Add(channel::kColor, 3);
  AttributeChannel& depth = samples.Add(channel::kDepth, 1);
  ParallelFor(0, rayset.lattice().size(), [&](std::int64_t index) {
    Vec3 c = Vec3::Zero();
    const Ray ray = rayset.Support(rayset.lattice().ParamsAt(index));
    depth.at(index)[0] = float(spheres.Trace(ray, &c));
    for (int ch = 0; ch < 3; ++ch) color.at(index)[ch] = float(c[ch]);
  });
  Occm occm(rayset, depth_bits);
  occm.StoreSamples(rayset, samples);
  return occm;
}

// Sampled once per depth width and shared by the tests.
const Occm& SphereOccm(int depth_bits) {
  static const Occm occm8 = SampleSpheres(Spheres(), 8);
  static const Occm occm16 = SampleSpheres(Spheres(), 16);
  return depth_bits == 8 ? occm8 : occm16;
}

PinholeCamera Camera(const Vec3& center, const Vec3& target, double focal_px, double roll_rad = 0,
                     int width = 240, int height = 180) {
  Intrinsics k;
  k.width = width;
  k.height = height;
  k.fx = k.fy = focal_px;
  k.cx = width / 2.0;
  k.cy = height / 2.0;
  Isometry3 pose = LookAt(center, target, Vec3::UnitZ());
  pose.linear() = pose.linear() * Eigen::AngleAxisd(roll_rad, Vec3::UnitZ()).toRotationMatrix();
  return PinholeCamera(k, pose);
}

struct Comparison {
  double psnr_db = 0;
  double iou = 0;
};

// PSNR over the object pixels (where both images see the object: the colours), and the IoU of
// the silhouettes (where either does: the shapes).
Comparison Compare(const Spheres& spheres, const PinholeCamera& camera, const OccmView& view) {
  ImageF truth(camera.width(), camera.height(), 3, 0.f);
  ImageU8 truth_mask(camera.width(), camera.height(), 1);
  for (int y = 0; y < camera.height(); ++y) {
    for (int x = 0; x < camera.width(); ++x) {
      Vec3 c;
      const bool hit = std::isfinite(spheres.Trace(camera.PixelRay(x + 0.5, y + 0.5), &c));
      truth_mask.at(x, y) = hit ? 255 : 0;
      if (hit)
        for (int ch = 0; ch < 3; ++ch) truth.at(x, y, ch) = float(c[ch]);
    }
  }
  const ImageU8 truth8 = LinearToSrgb8(truth);
  double squared = 0;
  std::int64_t both = 0, either = 0, count = 0;
  for (int y = 0; y < camera.height(); ++y) {
    for (int x = 0; x < camera.width(); ++x) {
      const bool a = truth_mask.at(x, y) != 0, b = view.mask.at(x, y) != 0;
      both += a && b;
      either += a || b;
      if (!(a && b)) continue;
      ++count;
      for (int ch = 0; ch < 3; ++ch) {
        const double e = double(truth8.at(x, y, ch)) - view.color.at(x, y, ch);
        squared += e * e;
      }
    }
  }
  Comparison result;
  result.iou = either == 0 ? 1 : double(both) / double(either);
  result.psnr_db = 10 * std::log10(255.0 * 255.0 / std::max(squared / (3.0 * count), 1e-12));
  return result;
}

TEST(OccmRendererTest, MatchesRayTracingAcrossDistancesFocalLengthsAndDirections) {
  const Spheres spheres;
  for (int bits : {8, 16}) {
    const Occm& occm = SphereOccm(bits);
    OccmRenderer renderer(occm);
    struct Case {
      Vec3 center, target;
      double focal_px, roll_rad;
    };
    const std::vector<Case> cases = {
        {Vec3(8, 1, 0.2), Vec3(0, 0, 0), 650, 0},             // telephoto, far
        {Vec3(-1.6, 1.1, -0.3), Vec3(0, 0, 0), 90, 0},        // wide angle, close
        {Vec3(0.5, -2.5, 0.6), Vec3(0, 0, -0.2), 180, 0},     // high, looking down
        {Vec3(2.5, 2.5, -0.6), Vec3(0.2, 0, 0.3), 170, 0.5},  // low, looking up, rolled
        {Vec3(-3, -0.5, 0), Vec3(0, 0.6, 0), 180, 0},         // the object off-centre
    };
    for (const Case& c : cases) {
      const PinholeCamera camera = Camera(c.center, c.target, c.focal_px, c.roll_rad);
      const Comparison result = Compare(spheres, camera, renderer.Render(camera));
      EXPECT_GE(result.psnr_db, 30) << bits << " bits, viewpoint " << c.center.transpose();
      EXPECT_GE(result.iou, 0.98) << bits << " bits, viewpoint " << c.center.transpose();
    }
  }
}

TEST(OccmRendererTest, RefusesViewpointsInsideOrAboveTheCylinder) {
  const Occm& occm = SphereOccm(8);
  OccmRenderer renderer(occm);
  try {
    renderer.Render(Camera(Vec3(0.9, 0, 0), Vec3(0, 0, 0), 100));
    ADD_FAILURE() << "no error inside the cylinder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("inside the bounding cylinder"), std::string::npos);
  }
  try {
    renderer.Render(Camera(Vec3(3, 0, 1.2), Vec3(0, 0, 0), 100));
    ADD_FAILURE() << "no error above the cylinder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("height range"), std::string::npos);
  }
  EXPECT_EQ(OccmViewpointProblem(occm.rayset().cylinder(), Vec3(3, 0, 0.99)), "");
}

TEST(OccmRendererTest, ViewLookingAwayIsBackground) {
  const Occm& occm = SphereOccm(8);
  OccmRenderOptions options;
  options.background = {10, 20, 30};
  OccmRenderer renderer(occm, options);
  const OccmView view = renderer.Render(Camera(Vec3(3, 0, 0), Vec3(6, 1, 0), 100));
  for (int y = 0; y < view.mask.height(); ++y) {
    for (int x = 0; x < view.mask.width(); ++x) {
      ASSERT_EQ(view.mask.at(x, y), 0);
      ASSERT_EQ(view.color.at(x, y, 2), 30);
    }
  }
}

TEST(OccmRendererTest, IntermediateImageHasTheViewersCentreAndAHorizontalAxis) {
  // A straight-on view from mid-height: the intermediate image is the view itself up to the
  // crop, so both see the same number of object pixels.
  const Occm& occm = SphereOccm(8);
  OccmRenderer renderer(occm);
  const OccmView view = renderer.Render(Camera(Vec3(4, 0, 0), Vec3(0, 0, 0), 150, 0, 200, 200));
  const ImageU8 intermediate = renderer.IntermediateImage();
  int in_view = 0, in_intermediate = 0;
  for (int y = 0; y < view.mask.height(); ++y)
    for (int x = 0; x < view.mask.width(); ++x) in_view += view.mask.at(x, y) != 0;
  for (int y = 0; y < intermediate.height(); ++y)
    for (int x = 0; x < intermediate.width(); ++x)
      in_intermediate += intermediate.at(x, y, 0) + intermediate.at(x, y, 1) > 0;
  EXPECT_GT(in_view, 1000);
  EXPECT_NEAR(double(in_intermediate) / in_view, 1.0, 0.03);
}

}  // namespace
}  // namespace rayset::render

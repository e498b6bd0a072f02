#include "rayset/stereo/weak_consistency.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace rayset::stereo {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr int kWidth = 40, kHeight = 30;
constexpr double kFocal = 50, kBaseline = 0.1;

// Cameras of a 3 × 2 planar field looking along +z from the plane z = 0.
std::vector<PinholeCamera> FieldCameras() {
  Intrinsics k;
  k.width = kWidth;
  k.height = kHeight;
  k.fx = k.fy = kFocal;
  k.cx = kWidth / 2.0;
  k.cy = kHeight / 2.0;
  std::vector<PinholeCamera> cameras;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) {
      Isometry3 pose = Isometry3::Identity();
      pose.translation() = Vec3(c * kBaseline, r * kBaseline, 0);
      cameras.emplace_back(k, pose);
    }
  return cameras;
}

// Random 3D points, each at the centre of a random pixel of a random view and at an integer
// disparity (so that its projections fall on pixel centres), some of them in front of others.
std::vector<Vec3> RandomPoints(const std::vector<PinholeCamera>& cameras, int count,
                               unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Vec3> points;
  for (int i = 0; i < count; ++i) {
    const PinholeCamera& camera = cameras[rng() % cameras.size()];
    const int x = int(rng() % kWidth), y = int(rng() % kHeight), d = 1 + int(rng() % 8);
    const double z = kFocal * kBaseline / d;
    points.push_back(camera.world_from_cam() * (camera.PixelDirectionCam(x + 0.5, y + 0.5) * z));
  }
  return points;
}

// Lemma 1's disparity maps: every point projected into every view, the nearest one visible.
// With `nearest_visible` false, the last point drawn at a pixel wins instead.
std::vector<ImageF> ProjectPoints(const std::vector<PinholeCamera>& cameras,
                                  const std::vector<Vec3>& points, bool nearest_visible) {
  std::vector<ImageF> maps;
  for (const PinholeCamera& camera : cameras) {
    ImageF map(kWidth, kHeight, 1, kInf);
    for (const Vec3& point : points) {
      Vec2 pixel;
      double z = 0;
      if (!camera.Project(point, &pixel, &z)) continue;
      const int x = int(std::floor(pixel.x())), y = int(std::floor(pixel.y()));
      if (!map.Contains(x, y)) continue;
      const float d = float(kFocal * kBaseline / z);
      float& value = map.at(x, y);
      if (!nearest_visible || !std::isfinite(value) || d > value) value = d;
    }
    maps.push_back(std::move(map));
  }
  return maps;
}

TEST(WeakConsistencyTest, Lemma1MapsOfRandomPointSetsAreWeaklyConsistent) {
  const std::vector<PinholeCamera> cameras = FieldCameras();
  const PlanarFieldLattice lattice = PlanarFieldLatticeFromCameras(cameras);
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const std::vector<ImageF> maps = ProjectPoints(cameras, RandomPoints(cameras, 800, seed), true);
    EXPECT_EQ(CountWeakViolations(maps, lattice.warps), 0) << "seed " << seed;
    // Occlusions and the image borders make these maps strongly inconsistent.
    EXPECT_GT(CountStrongViolations(maps, lattice.warps), 0) << "seed " << seed;
  }
}

TEST(WeakConsistencyTest, MapsThatShowAnOccludedPointAreNotWeaklyConsistent) {
  const std::vector<PinholeCamera> cameras = FieldCameras();
  const PlanarFieldLattice lattice = PlanarFieldLatticeFromCameras(cameras);
  int inconsistent = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const std::vector<ImageF> maps =
        ProjectPoints(cameras, RandomPoints(cameras, 800, seed), false);
    inconsistent += CountWeakViolations(maps, lattice.warps) > 0;
  }
  EXPECT_EQ(inconsistent, 20);
}

TEST(WeakConsistencyTest, CountsEachViolatingPixelAndView) {
  // Two views side by side (w^{0,1}(x, d) = x − d), a 1-pixel-high strip.
  const ViewWarps warps({{0, 0}, {1, 0}}, 8, 1);
  std::vector<ImageF> maps = {ImageF(8, 1, 1, kInf), ImageF(8, 1, 1, kInf)};
  maps[0].at(5, 0) = 2;  // matches right pixel 3
  maps[1].at(3, 0) = 2;
  EXPECT_EQ(CountStrongViolations(maps, warps), 0);
  EXPECT_EQ(CountWeakViolations(maps, warps), 0);
  maps[1].at(3, 0) = 4;  // the right pixel sees a nearer point: weakly, not strongly consistent
  EXPECT_EQ(CountStrongViolations(maps, warps), 2);
  EXPECT_EQ(CountWeakViolations(maps, warps), 1);  // right pixel 3 at 4 sees left pixel 7
  maps[1].at(3, 0) = 1;                            // the left value would occlude the right one
  EXPECT_EQ(CountWeakViolations(maps, warps), 2);
  maps[0].at(1, 0) = 3;  // its right pixel −2 lies outside: strongly inconsistent only
  maps[1].at(3, 0) = 2;
  EXPECT_EQ(CountWeakViolations(maps, warps), 0);
  EXPECT_EQ(CountStrongViolations(maps, warps), 1);
}

}  // namespace
}  // namespace rayset::stereo

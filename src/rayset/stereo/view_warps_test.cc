#include "rayset/stereo/view_warps.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::stereo {
namespace {

TEST(ViewWarpsTest, OneToOneAndTransitive) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> pos(-4, 4), pix(-50, 80), disp(0, 30);
  std::vector<PixelIndex> positions;
  while (positions.size() < 7) {
    const PixelIndex p = {pos(rng), pos(rng)};
    if (std::find(positions.begin(), positions.end(), p) == positions.end()) positions.push_back(p);
  }
  const ViewWarps warps(positions, 40, 30);
  for (int trial = 0; trial < 2000; ++trial) {
    const int r = int(rng() % 7), s = int(rng() % 7), t = int(rng() % 7);
    const int x = pix(rng), y = pix(rng), d = disp(rng);
    const PixelIndex ts = warps.Warp(t, s, x, y, d);
    EXPECT_EQ(warps.Warp(s, t, ts[0], ts[1], d), (PixelIndex{x, y}));  // one-to-one
    const PixelIndex rs = warps.Warp(r, s, x, y, d);
    EXPECT_EQ(warps.Warp(s, t, rs[0], rs[1], d), warps.Warp(r, t, x, y, d));  // transitive
  }
}

TEST(ViewWarpsTest, RejectsBadSets) {
  EXPECT_THROW(ViewWarps({}, 4, 4), InputError);
  EXPECT_THROW(ViewWarps({{0, 0}}, 0, 4), InputError);
  EXPECT_THROW(ViewWarps({{0, 0}, {1, 0}, {0, 0}}, 4, 4), InputError);
}

Intrinsics FieldIntrinsics() {
  Intrinsics k;
  k.width = 64;
  k.height = 48;
  k.fx = k.fy = 70;
  k.cx = 32;
  k.cy = 24;
  return k;
}

// A cols × rows grid of cameras `spacing` apart, looking along `forward`, in a tilted world.
std::vector<PinholeCamera> GridCameras(int cols, int rows, double spacing) {
  const Vec3 origin(0.3, -1.2, 0.7), forward = Vec3(0.2, 1, -0.1).normalized();
  const Isometry3 base = LookAt(origin, origin + forward, Vec3::UnitZ());
  std::vector<PinholeCamera> cameras;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      Isometry3 pose = base;
      pose.translation() = origin + base.linear() * Vec3(c * spacing, r * spacing, 0);
      cameras.emplace_back(FieldIntrinsics(), pose);
    }
  return cameras;
}

TEST(ViewWarpsTest, FieldWarpsAgreeWithProjection) {
  const std::vector<PinholeCamera> cameras = GridCameras(3, 2, 0.25);
  const PlanarFieldLattice lattice = PlanarFieldLatticeFromCameras(cameras);
  EXPECT_NEAR(lattice.baseline, 0.25, 1e-12);
  EXPECT_EQ(lattice.warps.position(4), (PixelIndex{1, 1}));
  std::mt19937 rng(5);
  const double f = FieldIntrinsics().fx;
  for (int trial = 0; trial < 500; ++trial) {
    const int s = int(rng() % 6), t = int(rng() % 6);
    const int x = int(rng() % 64), y = int(rng() % 48), d = 1 + int(rng() % 12);
    // The 3D point at pixel p's centre whose stereo disparity is d: depth f · b / d.
    const double z = f * lattice.baseline / d;
    const Vec3 point =
        cameras[s].world_from_cam() * (cameras[s].PixelDirectionCam(x + 0.5, y + 0.5) * z);
    Vec2 pixel;
    ASSERT_TRUE(cameras[t].Project(point, &pixel));
    const PixelIndex q = lattice.warps.Warp(s, t, x, y, d);
    EXPECT_NEAR(pixel.x(), q[0] + 0.5, 1e-6);
    EXPECT_NEAR(pixel.y(), q[1] + 0.5, 1e-6);
  }
}

TEST(ViewWarpsTest, RejectsFieldsThatAreNotPlanarGrids) {
  std::vector<PinholeCamera> cameras = GridCameras(3, 2, 0.25);
  {
    auto moved = cameras;
    Isometry3 pose = moved[2].world_from_cam();
    pose.translation() += pose.linear() * Vec3(0.1, 0, 0);  // off the lattice
    moved[2] = PinholeCamera(FieldIntrinsics(), pose);
    EXPECT_THROW(PlanarFieldLatticeFromCameras(moved), InputError);
  }
  {
    auto moved = cameras;
    Isometry3 pose = moved[3].world_from_cam();
    pose.translation() += pose.linear() * Vec3(0, 0, 0.05);  // out of the plane
    moved[3] = PinholeCamera(FieldIntrinsics(), pose);
    EXPECT_THROW(PlanarFieldLatticeFromCameras(moved), InputError);
  }
  {
    auto turned = cameras;
    Isometry3 pose = turned[1].world_from_cam();
    pose.linear() = pose.linear() * Eigen::AngleAxisd(0.01, Vec3::UnitY()).toRotationMatrix();
    turned[1] = PinholeCamera(FieldIntrinsics(), pose);
    EXPECT_THROW(PlanarFieldLatticeFromCameras(turned), InputError);
  }
  {
    auto other = cameras;
    Intrinsics k = FieldIntrinsics();
    k.fx = k.fy = 71;
    other[5] = PinholeCamera(k, other[5].world_from_cam());
    EXPECT_THROW(PlanarFieldLatticeFromCameras(other), InputError);
  }
}

TEST(ViewWarpsTest, GridCellsMustAgreeWithTheLatticeUpToOneShift) {
  const ViewWarps warps({{0, 0}, {1, 0}, {0, 1}, {1, 1}}, 8, 8);
  EXPECT_NO_THROW(CheckLatticeCells(warps, {{2, 5}, {3, 5}, {2, 6}, {3, 6}}));
  try {
    CheckLatticeCells(warps, {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "view 2 has grid cell [1, 1] but its camera centre sits at column 0, row 1 of "
                 "the field's lattice");
  }
  EXPECT_THROW(CheckLatticeCells(warps, {{0, 0}}), InputError);
}

}  // namespace
}  // namespace rayset::stereo

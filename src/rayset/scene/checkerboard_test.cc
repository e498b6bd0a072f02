#include "rayset/scene/checkerboard.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/scene/synthetic_rig.h"

namespace rayset::scene {
namespace {

// Appendix B's camcorder at 320 × 240, distortion included.
Intrinsics AppendixB320() {
  Intrinsics k;
  k.width = 320;
  k.height = 240;
  k.fx = kAppendixBFx / 2;
  k.fy = kAppendixBFy / 2;
  k.cx = kAppendixBCx / 2;
  k.cy = kAppendixBCy / 2;
  k.k1 = kAppendixBK1;
  k.k2 = kAppendixBK2;
  return k;
}

TEST(CheckerboardTest, DetectedCornersMatchTheTrueProjectionWithoutBias) {
  const CheckerboardSpec board;
  const Intrinsics intrinsics = AppendixB320();
  const std::vector<Isometry3> poses = MakeCheckerboardPoses(board, intrinsics, 8, 7);
  ASSERT_EQ(poses.size(), 8u);
  const std::vector<Vec3> corners = CheckerboardCorners(board);
  ASSERT_EQ(corners.size(), 40u);
  double worst_px = 0, squares = 0;
  Vec2 bias = Vec2::Zero();
  int count = 0;
  for (const Isometry3& cam_from_board : poses) {
    // What a file holds: 8-bit sRGB of 4 x 4 rays a pixel, as the rig command writes it.
    const ImageU8 srgb = LinearToSrgb8(RenderCheckerboard(board, intrinsics, cam_from_board, 4));
    cv::Mat gray;
    cv::cvtColor(ToMat(srgb), gray, cv::COLOR_RGB2GRAY);
    std::vector<cv::Point2f> found;
    ASSERT_TRUE(
        cv::findChessboardCorners(gray, cv::Size(board.inner_cols, board.inner_rows), found));
    cv::cornerSubPix(gray, found, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
    ASSERT_EQ(found.size(), corners.size());
    const PinholeCamera camera(intrinsics, cam_from_board.inverse(Eigen::Isometry));
    // OpenCV may start from either end of the board: match each found corner to the nearest
    // true one (neighbours are over 10 px apart, far more than any error here). OpenCV puts
    // pixel centres at integers, rayset at half-integers (docs/conventions.md).
    for (const cv::Point2f& found_cv : found) {
      const Vec2 point(found_cv.x + 0.5, found_cv.y + 0.5);
      Vec2 error(std::numeric_limits<double>::infinity(), 0);
      for (const Vec3& corner : corners) {
        Vec2 pixel;
        ASSERT_TRUE(camera.Project(corner, &pixel));
        if ((point - pixel).norm() < error.norm()) error = point - pixel;
      }
      bias += error;
      squares += error.squaredNorm();
      worst_px = std::max(worst_px, error.norm());
      ++count;
    }
  }
  // The truth has no bias, and OpenCV's corners scatter about it by less than a tenth of a pixel
  // RMS (measured: bias 0.0075 px, RMS 0.087 px, worst 0.21 px, where perspective makes a
  // corner's four squares unequal at 12 to 20 pixels a square).
  ASSERT_EQ(count, 8 * 40);
  EXPECT_LT((bias / count).norm(), 0.02);
  EXPECT_LT(std::sqrt(squares / count), 0.1);
  EXPECT_LT(worst_px, 0.25);
}

TEST(CheckerboardTest, PosesKeepTheWholeCardInViewAndTilted) {
  const CheckerboardSpec board;
  const Intrinsics intrinsics = AppendixB320();
  const std::vector<Isometry3> poses = MakeCheckerboardPoses(board, intrinsics, 12, 3);
  ASSERT_EQ(poses.size(), 12u);
  for (const Isometry3& cam_from_board : poses) {
    // The board's normal is 10° to 35° off the optical axis, up to the roll.
    const double tilt_deg =
        std::acos(cam_from_board.linear().col(2).dot(Vec3::UnitZ())) * 180 / std::numbers::pi;
    EXPECT_GE(tilt_deg, 10 - 1e-9);
    EXPECT_LE(tilt_deg, 35 + 1e-9);
    // Every pixel of the border rows is background or card: the card never touches the edge.
    const ImageF image = RenderCheckerboard(board, intrinsics, cam_from_board, 1);
    for (int x = 0; x < intrinsics.width; ++x) EXPECT_NEAR(image.at(x, 0), 0.3, 1e-6);
  }
  const std::vector<Isometry3> again = MakeCheckerboardPoses(board, intrinsics, 12, 3);
  for (std::size_t i = 0; i < poses.size(); ++i)
    EXPECT_TRUE(poses[i].matrix() == again[i].matrix()) << i;
}

TEST(CheckerboardTest, ABoardTooBigForTheViewIsAnError) {
  CheckerboardSpec board;
  Intrinsics narrow = AppendixB320();
  narrow.width = 40;
  narrow.height = 16;
  try {
    MakeCheckerboardPoses(board, narrow, 2, 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "a 8x5 checkerboard of 0.03 m squares cannot be placed whole in a 40x16 view");
  }
}

}  // namespace
}  // namespace rayset::scene

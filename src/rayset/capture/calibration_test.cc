#include "rayset/capture/calibration.h"

#include <cmath>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "rayset/capture/testing.h"
#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"

namespace rayset::capture {
namespace {
namespace fs = std::filesystem;

const char* kOpenCvData = "/usr/share/doc/opencv-doc/examples/data";

// OpenCV's sample chessboards (9x6 inner corners), 13 views of one camera.
TEST(CalibrationTest, OpenCvSampleBoardsAgreeWithTheirShippedCalibration) {
  if (!fs::exists(fs::path(kOpenCvData) / "left01.jpg")) GTEST_SKIP() << "opencv-doc missing";
  BoardSpec board;
  board.images_glob = std::string(kOpenCvData) + "/left*.jpg";
  for (int i : {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14})
    board.images.push_back(fmt::format("{}/left{:02d}.jpg", kOpenCvData, i));
  board.inner_corners = {9, 6};
  board.square_m = 0.025;
  const Calibration c = CalibrateFromBoards(board, {});
  EXPECT_EQ(c.boards_used.size(), 13u);
  EXPECT_TRUE(c.boards_not_found.empty());
  // left_intrinsics.yml (same images, fx = fy enforced, k3 free): f = 535.9, cx = 342.3,
  // cy = 235.6 in OpenCV's convention (+0.5 in rayset's). Our model (k1, k2 only) differs
  // slightly; the focal length agrees within 1 %.
  EXPECT_NEAR(c.intrinsics.fx, 535.9, 5.4);
  EXPECT_NEAR(c.intrinsics.fy, 535.9, 5.4);
  EXPECT_NEAR(c.intrinsics.cx, 342.8, 5.0);
  EXPECT_NEAR(c.intrinsics.cy, 236.1, 5.0);
  EXPECT_LT(c.intrinsics.k1, 0);  // barrel
  EXPECT_LT(c.rms_px, 0.5);
  EXPECT_EQ(c.intrinsics.p1, 0);
}

// A 9x6-corner board (10x7 squares, a white margin) ray traced through a camera with Zhang
// distortion, 3x3 samples per pixel.
ImageU8 RenderBoard(const PinholeCamera& camera, const Isometry3& cam_from_board, double square) {
  const int w = camera.width(), h = camera.height();
  ImageU8 image(w, h, 1);
  const Isometry3 board_from_cam = cam_from_board.inverse();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double sum = 0;
      for (int sy = 0; sy < 3; ++sy)
        for (int sx = 0; sx < 3; ++sx) {
          const Vec3 dir = camera.PixelDirectionCam(x + (sx + 0.5) / 3, y + (sy + 0.5) / 3);
          const Vec3 o = board_from_cam.translation();
          const Vec3 d = board_from_cam.linear() * dir;
          double value = 0.5;  // background
          if (std::abs(d.z()) > 1e-9) {
            const double t = -o.z() / d.z();
            const Vec3 p = o + t * d;
            // Squares run from -1 to 9 (columns) and -1 to 6 (rows) in units of `square`; the
            // inner corners sit at integer multiples 0..8, 0..5; a white margin of one square.
            const double u = p.x() / square, v = p.y() / square;
            if (t > 0 && u > -2 && u < 10 && v > -2 && v < 7) {
              value = 1.0;
              if (u > -1 && u < 9 && v > -1 && v < 6)
                value = (int(std::floor(u)) + int(std::floor(v))) % 2 == 0 ? 0.05 : 0.95;
            }
          }
          sum += value;
        }
      image.at(x, y) = std::uint8_t(std::lround(255 * sum / 9));
    }
  return image;
}

TEST(CalibrationTest, SyntheticBoardsWithAppendixBDistortionRecoverTheModel) {
  Intrinsics truth;
  truth.width = 480;
  truth.height = 360;
  truth.fx = 560;
  truth.fy = 572;
  truth.cx = 243.2;
  truth.cy = 176.9;
  // Appendix B's κ1, κ2 (Sony TRV120 at 640x480, f ≈ 800: normalised radii alike).
  truth.k1 = -0.26722;
  truth.k2 = 0.36963;
  const PinholeCamera camera(truth, Isometry3::Identity());
  const double square = 0.03;
  const fs::path dir = fs::path(::testing::TempDir()) / "synthetic_boards";
  fs::create_directories(dir);
  BoardSpec board;
  board.images_glob = (dir / "*.png").string();
  board.inner_corners = {9, 6};
  board.square_m = square;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> tilt(-0.45, 0.45), shift(-0.05, 0.05);
  for (int i = 0; i < 9; ++i) {
    Isometry3 cam_from_board = Isometry3::Identity();
    cam_from_board.linear() =
        (Eigen::AngleAxisd(tilt(rng), Vec3::UnitX()) * Eigen::AngleAxisd(tilt(rng), Vec3::UnitY()) *
         Eigen::AngleAxisd(0.3 * tilt(rng), Vec3::UnitZ()))
            .toRotationMatrix();
    // Board centre in front of the camera, near the image centre or its corners.
    const Vec3 centre(shift(rng), shift(rng), 0.5 + shift(rng));
    cam_from_board.translation() =
        centre - cam_from_board.linear() * Vec3(4 * square, 2.5 * square, 0);
    const std::string path = (dir / fmt::format("board{:02d}.png", i)).string();
    WriteImage(path, RenderBoard(camera, cam_from_board, square));
    board.images.push_back(path);
  }
  // A picture without a board is listed and skipped.
  const std::string blank = (dir / "board99.png").string();
  WriteImage(blank, ImageU8(truth.width, truth.height, 1, 128));
  board.images.push_back(blank);

  const Calibration c = CalibrateFromBoards(board, {});
  ASSERT_EQ(c.boards_not_found.size(), 1u);
  EXPECT_EQ(c.boards_not_found[0], blank);
  EXPECT_LT(std::abs(c.intrinsics.fx / truth.fx - 1), 0.01);
  EXPECT_LT(std::abs(c.intrinsics.fy / truth.fy - 1), 0.01);
  EXPECT_LT(c.rms_px, 0.3);
  const double rms = testing::UndistortionRmsPx(c.intrinsics, truth);
  EXPECT_LT(rms, 0.5) << "undistortion RMS " << rms << " px";
  std::printf(
      "synthetic boards: fx %.2f (truth %.2f), fy %.2f (%.2f), k1 %.4f, k2 %.4f, "
      "undistortion RMS %.3f px, reprojection RMS %.3f px\n",
      c.intrinsics.fx, truth.fx, c.intrinsics.fy, truth.fy, c.intrinsics.k1, c.intrinsics.k2, rms,
      c.rms_px);
}

TEST(CalibrationTest, FewerThanThreeBoardsIsAnErrorListingTheMissingOnes) {
  const fs::path dir = fs::path(::testing::TempDir()) / "blank_boards";
  fs::create_directories(dir);
  BoardSpec board;
  board.images_glob = (dir / "*.png").string();
  board.inner_corners = {9, 6};
  board.square_m = 0.03;
  for (int i = 0; i < 3; ++i) {
    board.images.push_back((dir / fmt::format("b{}.png", i)).string());
    WriteImage(board.images.back(), ImageU8(64, 48, 1, 200));
  }
  try {
    CalibrateFromBoards(board, {});
    FAIL() << "no board anywhere must be an error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("found in 0 of 3 images, calibration needs at least 3"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("b1.png"), std::string::npos) << message;
  }
}

TEST(CalibrationTest, ScalingForFieldsHalvesTheFocalAndPrincipalPoint) {
  Intrinsics k;
  k.width = 720;
  k.height = 480;
  k.fx = 796.58;
  k.fy = 812.23;
  k.cx = 321.26;
  k.cy = 233.78;
  k.k1 = -0.26722;
  const Intrinsics half = ScaleIntrinsics(k, 0.5);
  EXPECT_EQ(half.width, 360);
  EXPECT_EQ(half.height, 240);
  EXPECT_DOUBLE_EQ(half.fx, 398.29);
  EXPECT_DOUBLE_EQ(half.cy, 116.89);
  EXPECT_DOUBLE_EQ(half.k1, k.k1);
}

}  // namespace
}  // namespace rayset::capture

#include "rayset/scene/checkerboard.h"

#include <array>
#include <cmath>
#include <numbers>

#include "rayset/core/error.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/scene.h"
#include "rayset/scene/seeded_random.h"

namespace rayset::scene {
namespace {

// Albedo of the black squares and of the white squares and card.
constexpr double kBlack = 0.04, kWhite = 0.85;

// The card's corners in the board frame: the squares plus a margin of one square.
std::array<Vec3, 4> CardCorners(const CheckerboardSpec& board) {
  const double s = board.square_m;
  const double x0 = -2 * s, y0 = -2 * s;
  const double x1 = (board.inner_cols + 1) * s, y1 = (board.inner_rows + 1) * s;
  return {Vec3(x0, y0, 0), Vec3(x1, y0, 0), Vec3(x1, y1, 0), Vec3(x0, y1, 0)};
}

}  // namespace

void CheckerboardSpec::Check() const {
  CheckInput(inner_cols >= 2 && inner_rows >= 2,
             "checkerboard {}x{} needs at least 2x2 inner corners", inner_cols, inner_rows);
  CheckInput(std::isfinite(square_m) && square_m > 0, "checkerboard square {} m must be positive",
             square_m);
}

std::vector<Vec3> CheckerboardCorners(const CheckerboardSpec& board) {
  board.Check();
  std::vector<Vec3> corners;
  for (int j = 0; j < board.inner_rows; ++j)
    for (int i = 0; i < board.inner_cols; ++i)
      corners.emplace_back(i * board.square_m, j * board.square_m, 0);
  return corners;
}

std::vector<Isometry3> MakeCheckerboardPoses(const CheckerboardSpec& board,
                                             const Intrinsics& intrinsics, int count,
                                             std::uint64_t seed) {
  board.Check();
  intrinsics.Check();
  CheckInput(count >= 1, "checkerboard views {} must be at least 1", count);
  const std::array<Vec3, 4> card = CardCorners(board);
  const Vec3 card_center = 0.5 * (card[0] + card[2]);
  const double card_width_m = (card[1] - card[0]).norm();
  // At this distance the card, seen square on, spans 60 % of the image's width.
  const double card_fraction = 0.6;
  const double distance_m = intrinsics.fx * card_width_m / (card_fraction * intrinsics.width);
  const double margin_px = 3;
  SeededRandom random(seed);
  std::vector<Isometry3> poses;
  for (int attempt = 0; int(poses.size()) < count; ++attempt) {
    CheckInput(attempt < 2000 * count,
               "a {}x{} checkerboard of {} m squares cannot be placed whole in a {}x{} view",
               board.inner_cols, board.inner_rows, board.square_m, intrinsics.width,
               intrinsics.height);
    const double tilt_rad = random.Uniform(10, 35) * std::numbers::pi / 180;
    const double tilt_axis_rad = random.Uniform(0, 2 * std::numbers::pi);
    const double roll_rad = random.Uniform(-25, 25) * std::numbers::pi / 180;
    const Mat3 rotation =
        Eigen::AngleAxisd(tilt_rad, Vec3(std::cos(tilt_axis_rad), std::sin(tilt_axis_rad), 0))
            .toRotationMatrix() *
        Eigen::AngleAxisd(roll_rad, Vec3::UnitZ()).toRotationMatrix();
    // The card's centre on the ray through a random point of the middle of the image.
    const double u = random.Uniform(0.3, 0.7) * intrinsics.width;
    const double v = random.Uniform(0.3, 0.7) * intrinsics.height;
    const Vec3 ray((u - intrinsics.cx) / intrinsics.fx, (v - intrinsics.cy) / intrinsics.fy, 1);
    const double depth_m = distance_m * random.Uniform(0.95, 1.25);
    Isometry3 cam_from_board = Isometry3::Identity();
    cam_from_board.linear() = rotation;
    cam_from_board.translation() = depth_m * ray - rotation * card_center;
    const PinholeCamera camera(intrinsics, cam_from_board.inverse(Eigen::Isometry));
    // Corner detectors need squares of a few pixels: no neighbouring inner corners closer than
    // 70 % of their distance seen square on.
    const double min_step_px = 0.7 * card_fraction * intrinsics.width / (board.inner_cols + 3);
    bool inside = true;
    for (int j = 0; j < board.inner_rows && inside; ++j)
      for (int i = 0; i < board.inner_cols && inside; ++i) {
        Vec2 at, right, below;
        const Vec3 corner(i * board.square_m, j * board.square_m, 0);
        inside = camera.Project(corner, &at) &&
                 camera.Project(corner + Vec3(board.square_m, 0, 0), &right) &&
                 camera.Project(corner + Vec3(0, board.square_m, 0), &below) &&
                 (right - at).norm() >= min_step_px && (below - at).norm() >= min_step_px;
      }
    // The card's outline (its edges sampled, as distortion bends them) inside the image.
    for (int e = 0; e < 4 && inside; ++e)
      for (int step = 0; step <= 16 && inside; ++step) {
        const Vec3 point = card[e] + (card[(e + 1) % 4] - card[e]) * (step / 16.0);
        Vec2 pixel;
        inside = camera.Project(point, &pixel) && pixel.x() >= margin_px &&
                 pixel.y() >= margin_px && pixel.x() <= intrinsics.width - margin_px &&
                 pixel.y() <= intrinsics.height - margin_px;
      }
    if (inside) poses.push_back(cam_from_board);
  }
  return poses;
}

ImageF RenderCheckerboard(const CheckerboardSpec& board, const Intrinsics& intrinsics,
                          const Isometry3& cam_from_board, int supersampling) {
  board.Check();
  const std::array<Vec3, 4> card = CardCorners(board);
  const double s = board.square_m;
  Scene scene;
  // The squares, cell (0, 0) black, in front of the card (a millimetre behind them, away from
  // the camera) that makes the white margin.
  Rectangle squares;
  squares.corner = Vec3(-s, -s, 0);
  squares.edge_u = Vec3((board.inner_cols + 1) * s, 0, 0);
  squares.edge_v = Vec3(0, (board.inner_rows + 1) * s, 0);
  Material checker;
  checker.diffuse = Texture::Checker(Vec3::Constant(kBlack), Vec3::Constant(kWhite), s);
  scene.AddRectangle(squares, checker, "squares");
  Rectangle margin;
  margin.corner = card[0] + Vec3(0, 0, 1e-3);
  margin.edge_u = card[1] - card[0];
  margin.edge_v = card[3] - card[0];
  Material white;
  white.diffuse = Texture::Constant(Vec3::Constant(kWhite));
  scene.AddRectangle(margin, white, "card");
  scene.SetAmbient(Vec3::Ones());
  scene.Commit();
  ShadingOptions shading;
  shading.shadows = false;
  shading.background = Vec3::Constant(0.3);
  const PinholeCamera camera(intrinsics, cam_from_board.inverse(Eigen::Isometry));
  return RenderPinhole(scene, camera, shading, "", supersampling).color;
}

}  // namespace rayset::scene

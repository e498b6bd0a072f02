#pragma once

#include <cstdint>
#include <vector>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"

namespace rayset::scene {

// A printed calibration checkerboard (section 6.5.1, Zhang's method): (inner_cols + 1) ×
// (inner_rows + 1) squares, black and white, on white card one square wider all round.
//
// The board frame: origin at the first inner corner, x along the `inner_cols` corners, y along
// the `inner_rows` corners, z = x × y, pointing away from a camera that sees the printed side;
// inner corner (i, j) sits at (i · square_m, j · square_m, 0).
struct CheckerboardSpec {
  int inner_cols = 8;
  int inner_rows = 5;
  double square_m = 0.03;
  // Throws InputError for fewer than 2 × 2 inner corners or a square that is not positive.
  void Check() const;
};

// The inner corners in the board frame, x fastest (row j = 0 first).
std::vector<Vec3> CheckerboardCorners(const CheckerboardSpec& board);

// `count` poses of the board in front of a camera (cam_from_board, OpenCV axes) for calibration:
// tilted by 10° to 35° about an axis in the board's plane and rolled up to ±25°, spread over the
// image, near enough that the card spans 50 % to 60 % of its width, with the whole card in view
// (distortion included) a few pixels inside the border and no two neighbouring corners closer
// than 70 % of their distance seen square on (so that corner detectors find every board).
// The same seed gives the same poses.
// Throws InputError when the card cannot be seen whole through these intrinsics.
std::vector<Isometry3> MakeCheckerboardPoses(const CheckerboardSpec& board,
                                             const Intrinsics& intrinsics, int count,
                                             std::uint64_t seed);

// The board as the camera sees it (distortion included), in linear RGB: black squares of
// albedo 0.04, white ones and the card 0.85, under uniform light, on a grey background (0.3).
// `supersampling` as in RenderPinhole: n × n rays per pixel.
ImageF RenderCheckerboard(const CheckerboardSpec& board, const Intrinsics& intrinsics,
                          const Isometry3& cam_from_board, int supersampling);

}  // namespace rayset::scene

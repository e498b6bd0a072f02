#pragma once

#include <string>
#include <vector>

#include "rayset/capture/rig.h"
#include "rayset/core/camera.h"
#include "rayset/core/image.h"

namespace rayset::capture {

struct CalibrationOptions {
  // Also estimate the tangential terms p1, p2 (off: they are held at 0, as Appendix B's model).
  bool tangential = false;
  // The fewest images in which the board must be found (Zhang's method needs three views for
  // the five intrinsics without constraints).
  int min_boards = 3;

  void Check() const;
};

// Section 6.5.1: a camera's intrinsics and distortion (k1, k2, optionally p1, p2; k3 held at 0)
// from views of a checkerboard by Zhang's method (OpenCV calib3d), in rayset's pixel convention.
struct Calibration {
  Intrinsics intrinsics;
  // The root mean square distance between the detected corners and the corners the model
  // reprojects, in pixels.
  double rms_px = 0;
  std::vector<std::string> boards_used;
  std::vector<std::string> boards_not_found;
};

// The inner corners of a board in a grey image, refined to sub-pixel positions, in rayset's
// continuous pixel coordinates (pixel centres at i + 0.5); empty when the board is not found.
std::vector<Vec2> FindBoardCorners(const ImageU8& gray, const std::array<int, 2>& inner_corners);

// Calibrates from the board images named in `board`; `progress_label` labels progress. Throws
// InputError when images differ in size, or when the board is found in fewer than
// `options.min_boards` of them (the message lists the images without a board).
Calibration CalibrateFromBoards(const BoardSpec& board, const CalibrationOptions& options);

// Intrinsics for images resized by `scale` (a de-interlaced field of a calibrated frame:
// 0.5): focal lengths and principal point scale, the distortion of normalised coordinates
// does not.
Intrinsics ScaleIntrinsics(const Intrinsics& intrinsics, double scale);

}  // namespace rayset::capture

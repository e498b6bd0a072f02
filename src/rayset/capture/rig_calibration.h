#pragma once

#include <array>
#include <string>
#include <vector>

#include "rayset/capture/calibration.h"
#include "rayset/capture/rig.h"
#include "rayset/capture/rig_files.h"

namespace rayset::capture {

// One board calibration of a rig and the cameras that use it.
struct BoardCalibration {
  Calibration calibration;
  std::string images_glob;
  std::vector<int> cameras;
};

struct RigCalibrationResult {
  RigCalibration calibration;
  std::vector<BoardCalibration> boards;
};

// Calibrates every camera of the rig for its pictures of `picture_size` (frames of
// `frame_size`; the two differ for interlaced video): the rig's shared board once, a camera's
// own board, or its intrinsics as given (for its frames). Board images may show either size:
// boards of frame size are calibrated on whole frames and scaled to the pictures
// (ScaleIntrinsics). Throws InputError for boards of another size, or from
// CalibrateFromBoards.
RigCalibrationResult CalibrateRig(const Rig& rig, const std::array<int, 2>& frame_size,
                                  const std::array<int, 2>& picture_size,
                                  const CalibrationOptions& options);

}  // namespace rayset::capture

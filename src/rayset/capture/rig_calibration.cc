#include "rayset/capture/rig_calibration.h"

#include "rayset/core/error.h"

namespace rayset::capture {
namespace {

// The scale from the size the intrinsics were found at to the pictures'.
double ScaleToPictures(const std::array<int, 2>& size, const std::array<int, 2>& frame_size,
                       const std::array<int, 2>& picture_size, const std::string& what) {
  if (size == picture_size) return 1;
  CheckInput(size == frame_size, "{}: the boards are {}x{} but the frames are {}x{}{}", what,
             size[0], size[1], frame_size[0], frame_size[1],
             frame_size == picture_size ? std::string()
                                        : fmt::format(" and the de-interlaced pictures {}x{}",
                                                      picture_size[0], picture_size[1]));
  return double(picture_size[0]) / frame_size[0];
}

}  // namespace

RigCalibrationResult CalibrateRig(const Rig& rig, const std::array<int, 2>& frame_size,
                                  const std::array<int, 2>& picture_size,
                                  const CalibrationOptions& options) {
  RigCalibrationResult result;
  const int n = int(rig.cameras.size());
  result.calibration.intrinsics.resize(n);
  result.calibration.rms_px.resize(n);
  const auto use_board = [&](const BoardSpec& board, const std::vector<int>& cameras) {
    BoardCalibration done{CalibrateFromBoards(board, options), board.images_glob, cameras};
    const Intrinsics& k = done.calibration.intrinsics;
    const double scale =
        ScaleToPictures({k.width, k.height}, frame_size, picture_size, board.images_glob);
    for (int i : cameras) {
      result.calibration.intrinsics[i] = ScaleIntrinsics(k, scale);
      result.calibration.rms_px[i] = done.calibration.rms_px * scale;
    }
    result.boards.push_back(std::move(done));
  };

  std::vector<int> shared;
  for (int i = 0; i < n; ++i) {
    const RigCamera& camera = rig.cameras[i];
    if (camera.calibration) {
      use_board(*camera.calibration, {i});
    } else if (camera.intrinsics) {
      Intrinsics k = *camera.intrinsics;
      k.width = frame_size[0];
      k.height = frame_size[1];
      result.calibration.intrinsics[i] =
          ScaleIntrinsics(k, double(picture_size[0]) / frame_size[0]);
      result.calibration.rms_px[i] = 0;
    } else {
      shared.push_back(i);
    }
  }
  if (!shared.empty()) use_board(*rig.calibration, shared);
  return result;
}

}  // namespace rayset::capture

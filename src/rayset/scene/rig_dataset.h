#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rayset/scene/camera_render.h"
#include "rayset/scene/checkerboard.h"
#include "rayset/scene/scene.h"
#include "rayset/scene/synthetic_rig.h"

namespace rayset::scene {

// What a synthetic rig's dataset holds besides the cameras' recordings (docs/rig.md).
struct RigDatasetOptions {
  ShadingOptions shading;
  // Colour of a pixel: the mean of N × N rays over it (the checkerboards take at least 4).
  int supersampling = 2;
  // Each camera's recording as one H.264 MP4 file instead of a PNG sequence.
  bool mp4 = false;
  // A WAV track per camera of clicks at known rig-clock times, heard from the camera's start.
  bool audio = true;
  // Checkerboard images for calibration (0: none), their board, and the seed of their poses
  // and of the clicks.
  int boards = 12;
  CheckerboardSpec board;
  std::uint64_t seed = 1;
};

// What was written, for the user's summary.
struct RigDatasetSummary {
  int boards = 0;
  double min_offset_s = 0, max_offset_s = 0;
  double max_turn_deg = 0;
};

// The folders WriteRigDataset writes into, below `dir`: boards/, audio/ and one per camera of
// a PNG rig (cam_C_R/), as they apply.
std::vector<std::string> RigDatasetFolders(const SyntheticRig& rig,
                                           const RigDatasetOptions& options,
                                           const std::string& dir);

// Writes the dataset of `rig` filming `scene` (described as `description`) into `dir`, which
// must exist and be empty, as must the RigDatasetFolders: RIG.json (the capture module's input),
// per camera cam_C_R/NNNN.png or cam_C_R.mp4 and audio/cam_C_R.wav, boards/NN.png, and the truth:
// rig_truth.json (offsets, rotations, intrinsics, distortion, board poses, click times) and
// truth_cameras.json (the cameras as a transforms.json). The checkerboards come first, so a board
// that cannot be placed leaves no recordings behind. Prints progress; sets the scene's time.
RigDatasetSummary WriteRigDataset(Scene* scene, const std::string& description,
                                  const SyntheticRig& rig, const RigDatasetOptions& options,
                                  const std::string& dir);

}  // namespace rayset::scene

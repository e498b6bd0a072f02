#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "rayset/core/camera.h"

namespace rayset::capture {

// A checkerboard calibration (section 6.5.1): the board images and the board's geometry.
struct BoardSpec {
  // The images' glob, resolved against the rig file's folder, and the files it matched (sorted).
  std::string images_glob;
  std::vector<std::string> images;
  // Inner corners per row and per column of the board (OpenCV's pattern size).
  std::array<int, 2> inner_corners = {0, 0};
  // Side of a square in metres (sets only the boards' poses, never the intrinsics).
  double square_m = 0;
};

// How a camera recorded its frames: progressive, or interlaced with the field holding the top
// scan line (the upper field) first or second in time (section 6.5.2).
enum class Interlacing { kProgressive, kTopFirst, kBottomFirst };

// One camera of the rig: where its frames are, its grid cell and how it is calibrated.
struct RigCamera {
  // [column, row], row 0 at the top.
  std::array<int, 2> grid = {0, 0};
  // Exactly one of a video file or an image sequence (a sorted glob), resolved.
  std::string video;
  std::string images_glob;
  // Its own board calibration, or intrinsics given directly (the transforms.json keys
  // fl_x fl_y cx cy k1 k2 p1 p2; width and height are the frames'); neither: the rig's board.
  std::optional<BoardSpec> calibration;
  std::optional<Intrinsics> intrinsics;

  std::string Name() const;  // "camera [c, r]"
};

// RIG.json (DESIGN.md, "Dynamic rigs"): a planar grid of cameras filming one scene.
struct Rig {
  std::string path;
  double fps = 0;
  // Metres between the centres of adjacent columns and of adjacent rows.
  std::array<double, 2> spacing_m = {0, 0};
  Interlacing interlacing = Interlacing::kProgressive;
  std::optional<BoardSpec> calibration;  // shared by the cameras without their own
  std::vector<RigCamera> cameras;        // in row-major grid order
  int cols = 0;
  int rows = 0;

  // The index of the camera at grid cell [c, r], or -1.
  int CameraAt(int col, int row) const;
  // Pictures per second of the rig's cameras: fields for interlaced videos, frames otherwise.
  double PictureRate() const { return interlacing == Interlacing::kProgressive ? fps : 2 * fps; }
};

// Reads and checks a RIG.json. Throws InputError naming the file and the problem: malformed
// JSON, a missing or wrong-typed key, a non-positive fps or spacing, a camera with neither or
// both of `video` and `images`, a glob that matches nothing, a camera without a calibration,
// two cameras in one cell, or cells that do not fill a COLS × ROWS grid.
Rig ReadRig(const std::string& path);

// The files a glob matches, sorted by name; throws InputError naming `what` when none does.
std::vector<std::string> GlobSorted(const std::string& pattern, const std::string& what);

}  // namespace rayset::capture

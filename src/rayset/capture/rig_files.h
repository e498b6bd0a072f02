#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "rayset/capture/rig.h"
#include "rayset/core/camera.h"

namespace rayset::capture {

// The files the capture steps leave in OUT (DESIGN.md, "Dynamic rigs"), one entry per camera of
// the rig in the rig's order (Rig::cameras). Readers throw InputError naming the file when it is
// malformed or names other grid cells than the rig's, so that a step never reuses another rig's
// results.

// OUT/calibration.json: the intrinsics of each camera's pictures (de-interlaced ones for
// interlaced video) and the reprojection RMS of its calibration (0 where given directly).
struct RigCalibration {
  std::vector<Intrinsics> intrinsics;
  std::vector<double> rms_px;
};
void WriteRigCalibration(const std::string& path, const Rig& rig, const RigCalibration& calib);
RigCalibration ReadRigCalibration(const std::string& path, const Rig& rig);

// OUT/sync.json: offset_s of each camera on the rig clock (its picture j was taken at
// j / picture rate + offset_s; the offsets average to 0), and how they were found.
struct RigSync {
  std::vector<double> offset_s;
  std::string method;
};
void WriteRigSync(const std::string& path, const Rig& rig, const RigSync& sync);
RigSync ReadRigSync(const std::string& path, const Rig& rig);

// OUT/rectification.json: for each camera the rotation taking a direction in its own
// undistorted frame to the rig frame, both in the OpenCV axes (x right, y down, z forward).
struct RigRectification {
  std::vector<Eigen::Matrix3d> rig_from_cam;
  std::string method;
};
void WriteRigRectification(const std::string& path, const Rig& rig, const RigRectification& rect);
RigRectification ReadRigRectification(const std::string& path, const Rig& rig);

// Writes `text` to `path` through a temporary file renamed over it, so that a failed step never
// leaves a half-written file; a file that already holds `text` is left as it is (its time
// too, so that the steps made from it stay current). Throws InputError when the file cannot be
// written.
void WriteTextFile(const std::string& path, const std::string& text);

}  // namespace rayset::capture

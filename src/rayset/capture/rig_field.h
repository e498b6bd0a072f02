#pragma once

#include <string>
#include <vector>

#include "rayset/capture/field_steps.h"
#include "rayset/capture/picture_sequence.h"
#include "rayset/capture/rectified_view.h"
#include "rayset/capture/rig.h"
#include "rayset/capture/rig_files.h"

namespace rayset::capture {

// The rig clock's time steps k / fps that every camera covers: from the latest first picture
// to the earliest last one (camera i's picture j was taken at j / rate + offset_i).
struct RigTimeline {
  double begin_s = 0;
  double fps = 0;
  int steps = 0;
  double Time(int step) const { return begin_s + step / fps; }
};
// Throws InputError when the cameras share no instant (offsets larger than the videos).
RigTimeline CommonTimeline(const Rig& rig, const std::vector<int>& num_pictures,
                           const std::vector<double>& offset_s);

// The picture of a camera nearest rig time `time_s`, clamped to its pictures.
int NearestPicture(double time_s, double offset_s, double rate, int num_pictures);

// The rectified planar camera field of each time step (section 6.5.3 output, the input of
// section 6.5.4): every camera's nearest picture, undistorted and rotated onto the rig's
// common image plane (RectificationMap), at its grid position in the rig frame (DESIGN.md:
// camera (c, r) at (c·sx, −r·sy, 0), x right, y up, looking along −z).
// The folder of time step `step` in a field folder: `field_dir`/NNNN.
std::string StepDir(const std::string& field_dir, int step);

class RigFieldWriter {
 public:
  RigFieldWriter(const Rig& rig, const RigCalibration& calibration,
                 const RigRectification& rectification, const RigSync& sync,
                 std::vector<PictureSequence>* pictures);

  const RigTimeline& timeline() const { return timeline_; }
  const Intrinsics& rectified() const { return rectified_; }
  const std::vector<RectificationMap>& maps() const { return maps_; }

  // Every time step of the timeline, each in `field_dir`/NNNN (StepDir), nothing written.
  FieldSteps Steps(const std::string& field_dir) const;
  // Writes `dir`/images/cC_rR.png, the no-data masks `dir`/images/cC_rR_mask.png (255 where the
  // camera saw the pixel) and, last, `dir`/transforms.json for step `step`: a step whose
  // transforms.json exists is complete.
  void WriteStep(int step, const std::string& dir);

 private:
  const Rig& rig_;
  RigSync sync_;
  std::vector<PictureSequence>* pictures_;
  Intrinsics rectified_;
  std::vector<RectificationMap> maps_;
  RigTimeline timeline_;

  // The picture camera i gives for step `step`.
  int PictureOf(int camera, int step) const;
};

}  // namespace rayset::capture

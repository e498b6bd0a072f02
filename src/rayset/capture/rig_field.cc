#include "rayset/capture/rig_field.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/transforms.h"
#include "rayset/core/parallel.h"

namespace rayset::capture {
namespace fs = std::filesystem;

RigTimeline CommonTimeline(const Rig& rig, const std::vector<int>& num_pictures,
                           const std::vector<double>& offset_s) {
  const double rate = rig.PictureRate();
  double begin = -1e300, end = 1e300;
  for (std::size_t i = 0; i < num_pictures.size(); ++i) {
    begin = std::max(begin, offset_s[i]);
    end = std::min(end, (num_pictures[i] - 1) / rate + offset_s[i]);
  }
  CheckInput(end >= begin,
             "{}: the cameras share no instant: with their offsets the latest starts at {:.4g} s "
             "and the earliest ends at {:.4g} s",
             rig.path, begin, end);
  RigTimeline timeline;
  timeline.begin_s = begin;
  timeline.fps = rig.fps;
  timeline.steps = int(std::floor((end - begin) * rig.fps + 1e-9)) + 1;
  return timeline;
}

int NearestPicture(double time_s, double offset_s, double rate, int num_pictures) {
  const double j = std::round((time_s - offset_s) * rate);
  return int(std::clamp(j, 0.0, double(num_pictures - 1)));
}

RigFieldWriter::RigFieldWriter(const Rig& rig, const RigCalibration& calibration,
                               const RigRectification& rectification, const RigSync& sync,
                               std::vector<PictureSequence>* pictures)
    : rig_(rig), sync_(sync), pictures_(pictures) {
  rectified_ = RectifiedIntrinsics(calibration.intrinsics);
  for (std::size_t i = 0; i < rig.cameras.size(); ++i)
    maps_.emplace_back(calibration.intrinsics[i], rectification.rig_from_cam[i], rectified_);
  std::vector<int> counts;
  for (const PictureSequence& p : *pictures) counts.push_back(p.num_pictures());
  timeline_ = CommonTimeline(rig, counts, sync.offset_s);
}

std::string StepDir(const std::string& field_dir, int step) {
  return (fs::path(field_dir) / fmt::format("{:04d}", step)).string();
}

int RigFieldWriter::PictureOf(int camera, int step) const {
  return NearestPicture(timeline_.Time(step), sync_.offset_s[camera], rig_.PictureRate(),
                        (*pictures_)[camera].num_pictures());
}

FieldSteps RigFieldWriter::Steps(const std::string& field_dir) const {
  FieldSteps steps;
  steps.fps = timeline_.fps;
  steps.begin_s = timeline_.begin_s;
  for (int k = 0; k < timeline_.steps; ++k) {
    FieldStep step;
    step.step = k;
    step.time_s = timeline_.Time(k);
    for (std::size_t i = 0; i < rig_.cameras.size(); ++i)
      step.pictures.push_back(PictureOf(int(i), k));
    step.transforms = (fs::path(StepDir(field_dir, k)) / "transforms.json").string();
    steps.steps.push_back(std::move(step));
  }
  return steps;
}

void RigFieldWriter::WriteStep(int step, const std::string& dir) {
  CheckInput(step >= 0 && step < timeline_.steps, "time step {} is outside [0, {})", step,
             timeline_.steps);
  const std::string image_dir = (fs::path(dir) / "images").string();
  std::error_code error;
  fs::create_directories(image_dir, error);
  CheckInput(!error, "{}: cannot create ({})", image_dir, error.message());

  const int n = int(rig_.cameras.size());
  CameraSet field;
  field.base_dir = dir;
  field.intrinsics = rectified_;
  field.field = FieldSurfaceSpec{};
  field.frames.resize(n);
  ParallelFor(0, n, [&](std::int64_t i) {
    PictureSequence& pictures = (*pictures_)[i];
    const RigCamera& camera = rig_.cameras[i];
    const int j = PictureOf(int(i), step);
    const std::string name = fmt::format("c{}_r{}", camera.grid[0], camera.grid[1]);
    CameraFrame& frame = field.frames[i];
    frame.image_path = (fs::path(image_dir) / (name + ".png")).string();
    frame.mask_path = (fs::path(image_dir) / (name + "_mask.png")).string();
    WriteImage(frame.image_path, maps_[i].Apply(pictures.Picture(j)));
    WriteImage(frame.mask_path, maps_[i].valid());
    // The rig frame: camera (c, r) at (c·sx, −r·sy, 0); its OpenCV axes x right, y down,
    // z forward are the rig's x, −y, −z.
    Isometry3 rig_from_cam = Isometry3::Identity();
    rig_from_cam.linear() = Vec3(1, -1, -1).asDiagonal().toDenseMatrix();
    rig_from_cam.translation() =
        Vec3(camera.grid[0] * rig_.spacing_m[0], -camera.grid[1] * rig_.spacing_m[1], 0);
    frame.camera = PinholeCamera(rectified_, rig_from_cam);
    frame.grid = camera.grid;
  });
  WriteTransforms((fs::path(dir) / "transforms.json").string(), field);
}

}  // namespace rayset::capture

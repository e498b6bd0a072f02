#include "rayset/scene/rig_dataset.h"

#include <algorithm>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/atomic_file.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/transforms.h"
#include "rayset/core/io/video_io.h"
#include "rayset/core/io/wav.h"
#include "rayset/core/progress.h"
#include "rayset/core/srgb.h"
#include "rayset/scene/click_track.h"

namespace rayset::scene {
namespace {

using nlohmann::json;

std::string Join(const std::string& dir, const std::string& name) {
  return (std::filesystem::path(dir) / name).string();
}

std::string CameraName(const SyntheticRigCamera& camera) {
  return fmt::format("cam_{}_{}", camera.grid[0], camera.grid[1]);
}

const char* InterlacingName(Interlacing interlacing) {
  switch (interlacing) {
    case Interlacing::kTopFirst:
      return "top-first";
    case Interlacing::kBottomFirst:
      return "bottom-first";
    case Interlacing::kNone:
      break;
  }
  return "none";
}

json MatrixJson(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (int r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

void WriteJson(const std::string& path, const json& document) {
  WriteFileAtomically(path, document.dump(2) + "\n");
}

// rig_truth.json's description of the rig as a whole (the cameras and boards are added later).
json RigTruth(const std::string& description, const SyntheticRig& rig) {
  const SyntheticRigOptions& o = rig.options;
  json truth;
  truth["format"] = "rayset synthetic rig truth";
  truth["version"] = 1;
  truth["scene"] = description;
  truth["fps"] = o.fps;
  truth["frames"] = o.frames;
  truth["frame_time"] = "frame k of a camera is taken at k / fps + offset_s (its first field)";
  truth["size"] = {o.width, o.height};
  truth["spacing"] = {o.spacing_x_m, o.spacing_y_m};
  truth["interlaced"] = InterlacingName(o.interlacing);
  const Intrinsics& k = rig.intrinsics;
  truth["intrinsics"] = {{"fl_x", k.fx}, {"fl_y", k.fy}, {"cx", k.cx}, {"cy", k.cy},
                         {"k1", k.k1},   {"k2", k.k2},   {"p1", 0.0},  {"p2", 0.0}};
  truth["world_from_rig"] = MatrixJson(rig.world_from_rig.matrix());
  return truth;
}

// Writes boards/NN.png; returns their truth entries.
json WriteBoards(const SyntheticRig& rig, const RigDatasetOptions& options,
                 const std::vector<Isometry3>& poses, const std::string& dir, Progress& progress) {
  json boards = json::array();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::string name = fmt::format("boards/{:02d}.png", i);
    WriteImage(Join(dir, name),
               LinearToSrgb8(RenderCheckerboard(options.board, rig.intrinsics, poses[i],
                                                std::max(4, options.supersampling))));
    boards.push_back({{"image", name}, {"cam_from_board", MatrixJson(poses[i].matrix())}});
    progress.Advance();
  }
  return boards;
}

// The clicks of the audio tracks: at known rig-clock times over the span of every recording.
std::vector<double> ClickTimes(const SyntheticRig& rig, std::uint64_t seed) {
  const double duration_s = rig.options.frames / rig.options.fps;
  double first_start = 0, last_end = 0;
  for (const SyntheticRigCamera& camera : rig.cameras) {
    first_start = std::min(first_start, camera.offset_s);
    last_end = std::max(last_end, camera.offset_s + duration_s);
  }
  return MakeClickTimes(first_start, last_end, seed);
}

// Records camera `index` (its frames, and its audio track heard from its start); returns its
// RIG.json entry.
json WriteRecording(Scene* scene, const SyntheticRig& rig, int index,
                    const RigDatasetOptions& options, const std::vector<double>& clicks,
                    const std::string& dir, Progress& progress) {
  const SyntheticRigCamera& camera = rig.cameras[index];
  const std::string name = CameraName(camera);
  json entry;
  std::vector<ImageU8> video;
  for (int f = 0; f < rig.options.frames; ++f) {
    ImageU8 frame =
        LinearToSrgb8(RenderRigFrame(scene, rig, index, f, options.shading, options.supersampling));
    if (options.mp4)
      video.push_back(std::move(frame));
    else
      WriteImage(Join(dir, fmt::format("{}/{:04d}.png", name, f)), frame);
    progress.Advance();
  }
  if (options.mp4) {
    WriteMp4(Join(dir, name + ".mp4"), video, rig.options.fps);
    entry["video"] = name + ".mp4";
  } else {
    entry["images"] = name + "/*.png";
  }
  entry["grid"] = camera.grid;
  if (options.audio) {
    const std::string wav = "audio/" + name + ".wav";
    const ClickTrackOptions click_options;
    MonoAudio audio;
    audio.sample_rate_hz = click_options.sample_rate_hz;
    audio.samples = SynthesizeClickTrack(camera.offset_s, rig.options.frames / rig.options.fps,
                                         clicks, click_options, options.seed + 1 + index);
    WriteWav(Join(dir, wav), audio);
    entry["audio"] = wav;
  }
  return entry;
}

json CameraTruth(const SyntheticRig& rig, const SyntheticRigCamera& camera) {
  const Eigen::AngleAxisd turn(camera.rig_from_cam);
  return {
      {"grid", camera.grid},
      {"offset_s", camera.offset_s},
      {"offset_frames", camera.offset_s * rig.options.fps},
      {"rotation", MatrixJson(camera.rig_from_cam)},
      {"rotation_deg", turn.angle() * 180 / std::numbers::pi},
      {"center_rig",
       {camera.grid[0] * rig.options.spacing_x_m, -camera.grid[1] * rig.options.spacing_y_m, 0.0}}};
}

}  // namespace

std::vector<std::string> RigDatasetFolders(const SyntheticRig& rig,
                                           const RigDatasetOptions& options,
                                           const std::string& dir) {
  std::vector<std::string> folders;
  if (options.boards > 0) folders.push_back(Join(dir, "boards"));
  if (options.audio) folders.push_back(Join(dir, "audio"));
  if (!options.mp4)
    for (const SyntheticRigCamera& camera : rig.cameras)
      folders.push_back(Join(dir, CameraName(camera)));
  return folders;
}

RigDatasetSummary WriteRigDataset(Scene* scene, const std::string& description,
                                  const SyntheticRig& rig, const RigDatasetOptions& options,
                                  const std::string& dir) {
  options.board.Check();
  const std::vector<Isometry3> board_poses =
      options.boards > 0
          ? MakeCheckerboardPoses(options.board, rig.intrinsics, options.boards, options.seed)
          : std::vector<Isometry3>{};
  Progress progress("scene rig",
                    std::int64_t(rig.cameras.size()) * rig.options.frames + options.boards);

  json rig_json;
  rig_json["fps"] = rig.options.fps;
  rig_json["spacing"] = {rig.options.spacing_x_m, rig.options.spacing_y_m};
  if (rig.options.interlacing != Interlacing::kNone)
    rig_json["interlaced"] = InterlacingName(rig.options.interlacing);
  rig_json["truth"] = "rig_truth.json";
  json truth = RigTruth(description, rig);

  // Checkerboards first: a failed placement leaves no recordings behind.
  const json boards = WriteBoards(rig, options, board_poses, dir, progress);
  if (!board_poses.empty())
    rig_json["calibration"] = {
        {"images", "boards/*.png"},
        {"board_inner_corners", {options.board.inner_cols, options.board.inner_rows}},
        {"square", options.board.square_m}};
  truth["board"] = {{"inner_corners", {options.board.inner_cols, options.board.inner_rows}},
                    {"square", options.board.square_m},
                    {"corner_ij_at", "(i * square, j * square, 0) in the board frame"},
                    {"images", boards}};

  const std::vector<double> clicks = ClickTimes(rig, options.seed);
  if (options.audio)
    truth["audio"] = {
        {"sample_rate_hz", ClickTrackOptions().sample_rate_hz},
        {"events_s", clicks},
        {"sample_time", "sample n of a camera's track is heard at offset_s + n / rate"}};

  CameraSet true_cameras;
  true_cameras.base_dir = dir;
  true_cameras.intrinsics = rig.intrinsics;
  json cameras_json = json::array(), truth_cameras = json::array();
  RigDatasetSummary summary;
  summary.boards = int(board_poses.size());
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const SyntheticRigCamera& camera = rig.cameras[i];
    cameras_json.push_back(WriteRecording(scene, rig, int(i), options, clicks, dir, progress));
    truth_cameras.push_back(CameraTruth(rig, camera));
    const std::string name = CameraName(camera);
    CameraFrame frame;
    frame.image_path = Join(dir, options.mp4 ? name + ".mp4" : fmt::format("{}/0000.png", name));
    frame.camera = camera.camera;
    frame.grid = camera.grid;
    true_cameras.frames.push_back(frame);
    summary.min_offset_s = std::min(summary.min_offset_s, camera.offset_s);
    summary.max_offset_s = std::max(summary.max_offset_s, camera.offset_s);
    summary.max_turn_deg =
        std::max(summary.max_turn_deg,
                 Eigen::AngleAxisd(camera.rig_from_cam).angle() * 180 / std::numbers::pi);
  }
  rig_json["cameras"] = cameras_json;
  truth["cameras"] = truth_cameras;
  truth["scene_cameras"] = "truth_cameras.json";
  WriteTransforms(Join(dir, "truth_cameras.json"), true_cameras);
  WriteJson(Join(dir, "rig_truth.json"), truth);
  WriteJson(Join(dir, "RIG.json"), rig_json);
  return summary;
}

}  // namespace rayset::scene

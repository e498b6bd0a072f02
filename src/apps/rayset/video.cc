// rayset video: the capture side of a dynamic rig (section 6.5): RIG.json → calibration,
// synchronisation, rectification and a rectified camera field per time step. Each step is
// usable alone and reuses what an earlier one wrote to OUT.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/subcommands.h"
#include "rayset/capture/background.h"
#include "rayset/capture/picture_sequence.h"
#include "rayset/capture/rig.h"
#include "rayset/capture/rig_calibration.h"
#include "rayset/capture/rig_field.h"
#include "rayset/capture/rig_files.h"
#include "rayset/capture/rig_rectification.h"
#include "rayset/capture/synchronisation.h"
#include "rayset/core/error.h"
#include "rayset/core/parallel.h"
#include "rayset/core/progress.h"

namespace rayset::cli {
namespace {
namespace fs = std::filesystem;
using namespace rayset::capture;

struct VideoArgs {
  std::string rig, output_dir;
  CalibrationOptions calibration;
  std::string rectify = "auto";
  VanishingPointOptions vanishing;
  MatchRotationOptions matches;
  std::string sync_event;
  PictureSyncOptions sync;
  double time_s = -1;
  int first_step = 0, num_steps = -1;
  int threads = 0;
};

// What every step opens: the rig, its pictures, and OUT's paths.
struct Session {
  Rig rig;
  std::vector<PictureSequence> pictures;
  std::string out;
  std::string Path(const char* name) const { return JoinPath(out, name); }
  std::array<int, 2> frame_size() const {
    return {pictures[0].frame_width(), pictures[0].frame_height()};
  }
  std::array<int, 2> picture_size() const { return {pictures[0].width(), pictures[0].height()}; }
};

Session Open(const VideoArgs& args) {
  SetNumThreads(args.threads);
  Session s;
  s.rig = ReadRig(args.rig);
  s.pictures = OpenRigPictures(s.rig);
  s.out = args.output_dir;
  std::vector<std::string> inputs = {args.rig};
  for (const RigCamera& c : s.rig.cameras)
    if (!c.video.empty()) inputs.push_back(c.video);
  PrepareOutputDir(s.out, inputs);
  for (const char* name : {"calibration.json", "sync.json", "rectification.json"})
    CheckNotAnInput(s.Path(name), inputs);
  return s;
}

RigCalibration Calibrate(Session& s, const VideoArgs& args) {
  const RigCalibrationResult result =
      CalibrateRig(s.rig, s.frame_size(), s.picture_size(), args.calibration);
  for (const BoardCalibration& board : result.boards) {
    const Calibration& c = board.calibration;
    std::printf("%s: board found in %zu of %zu images, reprojection RMS %.3f px\n",
                board.images_glob.c_str(), c.boards_used.size(),
                c.boards_used.size() + c.boards_not_found.size(), c.rms_px);
    for (const std::string& f : c.boards_not_found)
      std::printf("  no board found in %s (skipped)\n", f.c_str());
  }
  for (std::size_t i = 0; i < s.rig.cameras.size(); ++i) {
    const Intrinsics& k = result.calibration.intrinsics[i];
    std::printf(
        "%s: %dx%d fl_x %.2f fl_y %.2f cx %.2f cy %.2f k1 %.5f k2 %.5f p1 %.5f p2 %.5f "
        "(RMS %.3f px)\n",
        s.rig.cameras[i].Name().c_str(), k.width, k.height, k.fx, k.fy, k.cx, k.cy, k.k1, k.k2,
        k.p1, k.p2, result.calibration.rms_px[i]);
  }
  WriteRigCalibration(s.Path("calibration.json"), s.rig, result.calibration);
  std::printf("%s\n", s.Path("calibration.json").c_str());
  return result.calibration;
}

// An earlier step's file when OUT has it, else the step run now (and its file written).
RigCalibration CalibrationOf(Session& s, const VideoArgs& args) {
  if (!fs::exists(s.Path("calibration.json"))) return Calibrate(s, args);
  RigCalibration calib = ReadRigCalibration(s.Path("calibration.json"), s.rig);
  for (const Intrinsics& k : calib.intrinsics)
    CheckInput(k.width == s.picture_size()[0] && k.height == s.picture_size()[1],
               "{}: calibrated for {}x{} pictures, the rig's are {}x{}; calibrate again",
               s.Path("calibration.json"), k.width, k.height, s.picture_size()[0],
               s.picture_size()[1]);
  std::printf("using %s\n", s.Path("calibration.json").c_str());
  return calib;
}

RigRectification Rectify(Session& s, const VideoArgs& args, const RigCalibration& calib) {
  const RectifyMethod method = ParseRectifyMethod(args.rectify);
  const int count = CommonPictureCount(s.pictures);
  std::vector<ImageU8> static_views(s.rig.cameras.size());
  {
    Progress progress("rectify: static views", std::int64_t(static_views.size()));
    ParallelFor(0, std::int64_t(static_views.size()), [&](std::int64_t i) {
      static_views[i] = MedianPicture(s.pictures[i], count);
      progress.Advance();
    });
  }
  const RigRectificationResult result =
      RectifyRig(s.rig, static_views, calib.intrinsics, method, args.vanishing, args.matches);
  for (const std::string& line : result.report) std::printf("%s\n", line.c_str());
  for (std::size_t i = 0; i < s.rig.cameras.size(); ++i) {
    const Eigen::AngleAxisd r(result.rectification.rig_from_cam[i]);
    const Vec3 v = r.angle() * r.axis() * 180 / M_PI;
    std::printf("%s: rotation %.3f deg (about x %+.3f, y %+.3f, z %+.3f deg)\n",
                s.rig.cameras[i].Name().c_str(), r.angle() * 180 / M_PI, v.x(), v.y(), v.z());
  }
  WriteRigRectification(s.Path("rectification.json"), s.rig, result.rectification);
  std::printf("%s\n", s.Path("rectification.json").c_str());
  return result.rectification;
}

RigRectification RectificationOf(Session& s, const VideoArgs& args, const RigCalibration& calib) {
  if (!fs::exists(s.Path("rectification.json"))) return Rectify(s, args, calib);
  std::printf("using %s\n", s.Path("rectification.json").c_str());
  return ReadRigRectification(s.Path("rectification.json"), s.rig);
}

RigSync Sync(Session& s, const VideoArgs& args) {
  RigSync sync;
  if (!args.sync_event.empty()) {
    sync = SyncFromEvent(s.rig, ParseSyncEvents(args.sync_event));
  } else {
    const RigCalibration calib = CalibrationOf(s, args);
    const RigRectification rect = RectificationOf(s, args, calib);
    const Intrinsics rectified = RectifiedIntrinsics(calib.intrinsics);
    std::vector<RectificationMap> maps;
    for (std::size_t i = 0; i < s.rig.cameras.size(); ++i)
      maps.emplace_back(calib.intrinsics[i], rect.rig_from_cam[i], rectified);
    const PictureSyncResult result = SyncFromPictures(s.rig, s.pictures, maps, args.sync);
    for (const PairSync& p : result.pairs)
      std::printf("%s - %s: shift %+.3f pictures, correlation %.3f%s\n",
                  s.rig.cameras[p.camera_a].Name().c_str(),
                  s.rig.cameras[p.camera_b].Name().c_str(), p.shift_pictures, p.correlation,
                  p.used ? "" : " (not used)");
    std::printf("pairs fit the offsets within %.3f pictures (RMS)\n", result.residual_pictures);
    sync = result.sync;
  }
  for (std::size_t i = 0; i < s.rig.cameras.size(); ++i)
    std::printf("%s: offset %+.5f s (%+.3f frames)\n", s.rig.cameras[i].Name().c_str(),
                sync.offset_s[i], sync.offset_s[i] * s.rig.fps);
  WriteRigSync(s.Path("sync.json"), s.rig, sync);
  std::printf("%s\n", s.Path("sync.json").c_str());
  return sync;
}

void RunInfo(const VideoArgs& args) {
  const Rig rig = ReadRig(args.rig);
  std::vector<PictureSequence> pictures = OpenRigPictures(rig);
  const char* interlacing = rig.interlacing == Interlacing::kProgressive ? "progressive"
                            : rig.interlacing == Interlacing::kTopFirst
                                ? "interlaced, top field first"
                                : "interlaced, bottom field first";
  std::printf("%s: %d x %d cameras, %.4g fps, %s, spacing %.4g x %.4g m\n", args.rig.c_str(),
              rig.cols, rig.rows, rig.fps, interlacing, rig.spacing_m[0], rig.spacing_m[1]);
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const RigCamera& c = rig.cameras[i];
    const PictureSequence& p = pictures[i];
    std::printf(
        "  %s: %s, %d frames of %dx%d%s (%.2f s)%s\n", c.Name().c_str(),
        c.video.empty() ? c.images_glob.c_str() : c.video.c_str(), p.num_frames(), p.frame_width(),
        p.frame_height(),
        p.interlaced()
            ? fmt::format(", {} fields of {}x{}", p.num_pictures(), p.width(), p.height()).c_str()
            : "",
        p.num_frames() / rig.fps,
        c.calibration  ? ", own board"
        : c.intrinsics ? ", intrinsics given"
                       : "");
  }
  const int common = CommonPictureCount(pictures);
  std::printf("common span: %d pictures (%.2f s) before synchronisation%s\n", common,
              common / rig.PictureRate(), [&] {
                for (const PictureSequence& p : pictures)
                  if (p.num_pictures() != common) return "; the longer videos' ends are unused";
                return "";
              }());
  if (rig.calibration)
    std::printf("calibration: %zu board images (%s), %dx%d inner corners, squares of %.4g m\n",
                rig.calibration->images.size(), rig.calibration->images_glob.c_str(),
                rig.calibration->inner_corners[0], rig.calibration->inner_corners[1],
                rig.calibration->square_m);
  std::printf("audio: not read (OpenCV decodes no audio)\n");
}

void RunField(const VideoArgs& args) {
  Session s = Open(args);
  const RigCalibration calib = CalibrationOf(s, args);
  const RigRectification rect = RectificationOf(s, args, calib);
  RigSync sync;
  if (!args.sync_event.empty() || !fs::exists(s.Path("sync.json"))) {
    sync = Sync(s, args);
  } else {
    std::printf("using %s\n", s.Path("sync.json").c_str());
    sync = ReadRigSync(s.Path("sync.json"), s.rig);
  }
  RigFieldWriter writer(s.rig, calib, rect, sync, &s.pictures);
  const RigTimeline& timeline = writer.timeline();
  int first = args.first_step, count = args.num_steps;
  if (args.time_s >= 0) {
    first = int(std::lround((args.time_s - timeline.begin_s) * timeline.fps));
    CheckInput(first >= 0 && first < timeline.steps,
               "--time {} s is outside the rig's common span [{:.4g}, {:.4g}] s", args.time_s,
               timeline.begin_s, timeline.Time(timeline.steps - 1));
    count = 1;
  }
  CheckInput(first >= 0 && first < timeline.steps, "--first-step {} is outside [0, {})", first,
             timeline.steps);
  if (count < 0) count = timeline.steps - first;
  CheckInput(count >= 1 && first + count <= timeline.steps,
             "--steps {} from step {} runs past the rig's {} time steps", count, first,
             timeline.steps);
  const std::string field_dir = s.Path("field");
  PrepareOutputDir(field_dir);
  nlohmann::json steps = nlohmann::json::array();
  const auto start = std::chrono::steady_clock::now();
  {
    Progress progress("field: time steps", count);
    for (int k = first; k < first + count; ++k) {
      const std::string dir = JoinPath(field_dir, fmt::format("{:04d}", k));
      const FieldStep step = writer.WriteStep(k, dir);
      steps.push_back({{"step", k},
                       {"time_s", step.time_s},
                       {"transforms", fmt::format("{:04d}/transforms.json", k)},
                       {"pictures", step.pictures}});
      progress.Advance();
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WriteTextFile(
      JoinPath(field_dir, "steps.json"),
      nlohmann::json({{"fps", timeline.fps}, {"begin_s", timeline.begin_s}, {"steps", steps}})
              .dump(2) +
          "\n");
  const Intrinsics& k = writer.rectified();
  std::printf(
      "%s: %d time steps (of %d, %.4g s to %.4g s) of a %dx%d field of %dx%d rectified "
      "views, f %.2f px (%.1f ms per step); %s lists them\n",
      field_dir.c_str(), count, timeline.steps, timeline.begin_s, timeline.Time(timeline.steps - 1),
      s.rig.cols, s.rig.rows, k.width, k.height, k.fx, 1000 * seconds / count,
      JoinPath(field_dir, "steps.json").c_str());
}

void AddCommon(CLI::App* cmd, VideoArgs& args, bool output) {
  cmd->add_option("RIG", args.rig, "The rig (RIG.json)")->required();
  if (output) cmd->add_option("-o,--output", args.output_dir, "Output folder")->required();
  cmd->add_option("--threads", args.threads, "Worker threads (0: one per core)")
      ->capture_default_str();
}

void AddCalibrationOptions(CLI::App* cmd, VideoArgs& args) {
  cmd->add_flag("--tangential", args.calibration.tangential,
                "Also estimate the tangential distortion p1, p2");
}

void AddRectifyOptions(CLI::App* cmd, VideoArgs& args) {
  cmd->add_option("--rectify", args.rectify,
                  "How to find the rotations: matches (features between neighbours), vanishing "
                  "(two families of parallel lines, the thesis's) or auto (matches, vanishing "
                  "points where matches fail)")
      ->capture_default_str();
}

void AddSyncOptions(CLI::App* cmd, VideoArgs& args) {
  cmd->add_option("--sync-event", args.sync_event,
                  "The frame of each camera nearest one event, COLxROW:FRAME,... (a half frame "
                  "is the second field); without it the offsets come from the pictures");
  cmd->add_option("--max-offset", args.sync.max_offset_s,
                  "Largest offset searched between neighbours (seconds)")
      ->capture_default_str();
  cmd->add_option("--sync-pictures", args.sync.max_pictures,
                  "Pictures per camera analysed for synchronisation")
      ->capture_default_str();
}

}  // namespace

void AddVideo(CLI::App& app) {
  auto args = std::make_shared<VideoArgs>();
  CLI::App* cmd = app.add_subcommand(
      "video", "A rig of videos (section 6.5): calibrate, synchronise, rectify, camera fields");
  cmd->require_subcommand(1);

  CLI::App* info = cmd->add_subcommand("info", "Print the rig's cameras, frames, fps and sizes");
  AddCommon(info, *args, false);
  info->callback([args] { RunInfo(*args); });

  CLI::App* calibrate = cmd->add_subcommand(
      "calibrate", "Zhang calibration from the rig's board images: OUT/calibration.json");
  AddCommon(calibrate, *args, true);
  AddCalibrationOptions(calibrate, *args);
  calibrate->callback([args] {
    Session s = Open(*args);
    Calibrate(s, *args);
  });

  CLI::App* rectify = cmd->add_subcommand(
      "rectify", "Rotations that make the views parallel: OUT/rectification.json");
  AddCommon(rectify, *args, true);
  AddCalibrationOptions(rectify, *args);
  AddRectifyOptions(rectify, *args);
  rectify->callback([args] {
    Session s = Open(*args);
    Rectify(s, *args, CalibrationOf(s, *args));
  });

  CLI::App* sync =
      cmd->add_subcommand("sync", "Offsets of the cameras on the rig clock: OUT/sync.json");
  AddCommon(sync, *args, true);
  AddCalibrationOptions(sync, *args);
  AddRectifyOptions(sync, *args);
  AddSyncOptions(sync, *args);
  sync->callback([args] {
    Session s = Open(*args);
    Sync(s, *args);
  });

  CLI::App* field = cmd->add_subcommand(
      "field",
      "A rectified planar camera field per time step k / fps: OUT/field/NNNN/transforms.json "
      "(read by rayset mvs and rayset render) and OUT/field/steps.json");
  AddCommon(field, *args, true);
  AddCalibrationOptions(field, *args);
  AddRectifyOptions(field, *args);
  AddSyncOptions(field, *args);
  field->add_option("--time", args->time_s, "Only the time step nearest this rig time (s)");
  field->add_option("--first-step", args->first_step, "First time step")->capture_default_str();
  field->add_option("--steps", args->num_steps, "Number of time steps (default: all)");
  field->callback([args] { RunField(*args); });
}

}  // namespace rayset::cli

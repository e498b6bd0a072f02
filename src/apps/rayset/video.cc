// rayset video: the capture side of a dynamic rig (section 6.5): RIG.json → calibration,
// synchronisation, rectification and a rectified camera field per time step. Each step is
// usable alone and reuses what an earlier one wrote to OUT.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/stereo_options.h"
#include "apps/rayset/subcommands.h"
#include "rayset/capture/background.h"
#include "rayset/capture/field_steps.h"
#include "rayset/capture/picture_sequence.h"
#include "rayset/capture/rig.h"
#include "rayset/capture/rig_calibration.h"
#include "rayset/capture/rig_field.h"
#include "rayset/capture/rig_files.h"
#include "rayset/capture/rig_rectification.h"
#include "rayset/capture/synchronisation.h"
#include "rayset/core/error.h"
#include "rayset/core/io/atomic_file.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/transforms.h"
#include "rayset/core/io/video_io.h"
#include "rayset/core/limits.h"
#include "rayset/core/parallel.h"
#include "rayset/core/progress.h"
#include "rayset/render/camera_field_render.h"
#include "rayset/render/camera_field_views.h"
#include "rayset/video/novel_video.h"
#include "rayset/video/space_time_path.h"
#include "rayset/video/step_disparities.h"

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
  // A range of time steps (field, depth) or of output frames (render), A:B.
  std::string frames;
  // depth: the per-step matching.
  DisparityRangeFlags range;
  bool no_stereo_motion = false;
  // render: the wanted views, the renderer, and the video.
  std::string cameras, path, method = "combined", between = "nearest";
  int path_frames = 60;
  bool redraw_moved = false;
  double fps = 0;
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
  // A malformed or empty --frames is refused before any work (whether it runs past the
  // recording is known once the recording is).
  if (!args.frames.empty()) ParseRange(args.frames, kMaxFrames, "--frames");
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

RigSync SyncOf(Session& s, const VideoArgs& args) {
  if (!args.sync_event.empty() || !fs::exists(s.Path("sync.json"))) return Sync(s, args);
  std::printf("using %s\n", s.Path("sync.json").c_str());
  return ReadRigSync(s.Path("sync.json"), s.rig);
}

// Whether a step written earlier still holds: its transforms.json (written last) exists and is
// newer than the files the step was made from.
bool StepIsCurrent(const Session& s, const FieldStep& step) {
  std::error_code error;
  const auto written = fs::last_write_time(step.transforms, error);
  if (error) return false;
  for (const char* name : {"calibration.json", "sync.json", "rectification.json"})
    if (fs::last_write_time(s.Path(name), error) > written || error) return false;
  return true;
}

// The half-open range of time steps --time or --frames names (all without either).
std::array<int, 2> StepRange(const VideoArgs& args, const RigTimeline& timeline) {
  if (args.time_s >= 0) {
    const int k = int(std::lround((args.time_s - timeline.begin_s) * timeline.fps));
    CheckInput(k >= 0 && k < timeline.steps,
               "--time {} s is outside the rig's common span [{:.4g}, {:.4g}] s", args.time_s,
               timeline.begin_s, timeline.Time(timeline.steps - 1));
    return {k, k + 1};
  }
  return ParseRange(args.frames.empty() ? ":" : args.frames, timeline.steps, "--frames");
}

// The field over time as planned: the writer of its steps, and OUT/field/steps.json listing
// every step of the recording (written, so that jobs over different ranges agree on it).
struct FieldPlan {
  std::unique_ptr<RigFieldWriter> writer;
  FieldSteps steps;
  std::string dir;
};

FieldPlan PlanFields(Session& s, const VideoArgs& args) {
  const RigCalibration calib = CalibrationOf(s, args);
  const RigRectification rect = RectificationOf(s, args, calib);
  const RigSync sync = SyncOf(s, args);
  FieldPlan plan;
  plan.writer = std::make_unique<RigFieldWriter>(s.rig, calib, rect, sync, &s.pictures);
  plan.dir = s.Path("field");
  PrepareOutputDir(plan.dir);
  plan.steps = plan.writer->Steps(plan.dir);
  WriteFieldSteps(JoinPath(plan.dir, "steps.json"), plan.steps);
  return plan;
}

// The rectified field of every step in [range[0], range[1]) that is not there yet; each step is
// independent of the others, so ranges can run as separate jobs.
void WriteFields(const Session& s, FieldPlan& plan, std::array<int, 2> range) {
  int written = 0;
  const auto start = std::chrono::steady_clock::now();
  {
    Progress progress("field: time steps", range[1] - range[0]);
    for (int k = range[0]; k < range[1]; ++k) {
      if (!StepIsCurrent(s, plan.steps.steps[k])) {
        plan.writer->WriteStep(k, StepDir(plan.dir, k));
        ++written;
      }
      progress.Advance();
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const RigTimeline& timeline = plan.writer->timeline();
  const Intrinsics& k = plan.writer->rectified();
  std::printf(
      "%s: time steps %d to %d (of %d, %.4g s to %.4g s; %d written now, %.1f ms each) of a "
      "%dx%d field of %dx%d rectified views, f %.2f px; %s lists them\n",
      plan.dir.c_str(), range[0], range[1] - 1, timeline.steps, timeline.begin_s,
      timeline.Time(timeline.steps - 1), written, written ? 1000 * seconds / written : 0.0,
      s.rig.cols, s.rig.rows, k.width, k.height, k.fx, JoinPath(plan.dir, "steps.json").c_str());
}

void RunField(const VideoArgs& args) {
  Session s = Open(args);
  FieldPlan plan = PlanFields(s, args);
  WriteFields(s, plan, StepRange(args, plan.writer->timeline()));
}

// The matching options the flags give.
video::StepDisparityOptions DepthOptions(const VideoArgs& args) {
  video::StepDisparityOptions options;
  ApplyDisparityRange(args.range, options.matching);
  options.stereo_motion = !args.no_stereo_motion;
  options.matching.Check();
  return options;
}

// The disparity maps of the steps in `range` (and the fields they need, steps k − 1 and k + 1
// for the stereo-motion check included).
void WriteDepth(Session& s, const VideoArgs& args, const FieldSteps& steps,
                std::array<int, 2> range) {
  const video::StepDisparityOptions options = DepthOptions(args);
  const auto start = std::chrono::steady_clock::now();
  int computed = 0;
  double given = 0, matched = 0;
  int removed = 0, added = 0;
  Progress progress("depth: time steps", range[1] - range[0]);
  for (int k = range[0]; k < range[1]; ++k) {
    if (!video::StepHasDisparities(steps, k)) {
      const video::StepDisparityReport report = video::FinishStep(steps, k, options);
      ++computed;
      given += report.given_fraction;
      matched += report.matched_fraction;
      removed += report.removed;
      added += report.added;
    }
    progress.Advance();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: disparity maps of time steps %d to %d (%d computed now, %.2f s each%s)%s\n",
              s.Path("field").c_str(), range[0], range[1] - 1, computed,
              computed ? seconds / computed : 0.0,
              computed
                  ? fmt::format("; {:.1f}% of pixels matched per frame, {:.1f}% given after the "
                                "stereo-motion check: {} removed, {} added",
                                100 * matched / computed, 100 * given / computed, removed, added)
                        .c_str()
                  : "",
              options.stereo_motion ? "" : " without the stereo-motion check");
}

// The time steps the wanted views draw on, as one range.
std::array<int, 2> StepsOfViews(const FieldSteps& steps,
                                const std::vector<video::SpaceTimeView>& views,
                                video::StepSampling sampling) {
  int first = int(steps.steps.size()), last = -1;
  for (const video::SpaceTimeView& view : views) {
    const video::StepsAtTime at = video::StepsAt(steps, view.time_s, sampling);
    first = std::min(first, at.first);
    last = std::max(last, at.first + (at.second_weight > 0 ? 1 : 0));
  }
  return {first, last + 1};
}

// `range` with the step before and the step after, which the stereo-motion check of its steps
// reads.
std::array<int, 2> WithNeighbours(std::array<int, 2> range, const FieldSteps& steps) {
  return {std::max(range[0] - 1, 0), std::min(range[1] + 1, int(steps.steps.size()))};
}

// The wanted views of --cameras or --path; their intrinsics default to `intrinsics` (the
// rectified views').
std::vector<video::SpaceTimeView> WantedViews(const VideoArgs& args, const Intrinsics& intrinsics,
                                              std::vector<std::string>* inputs) {
  CheckInput(args.cameras.empty() != args.path.empty(),
             "give exactly one of --cameras CAMS.json and --path PATH.json");
  if (!args.cameras.empty()) {
    inputs->push_back(args.cameras);
    return video::ReadSpaceTimeViews(args.cameras, intrinsics, inputs);
  }
  inputs->push_back(args.path);
  return video::InterpolateSpaceTimePath(video::ReadSpaceTimeViews(args.path, intrinsics, inputs),
                                         args.path_frames);
}

// OUT/frames/views.json: what the frames show (the views and the renderer). Frames an earlier
// run left are kept only when they show the same; otherwise the run is refused, so that a
// novel video never mixes two sets of views.
void CheckSameViews(const std::string& path, const std::vector<video::SpaceTimeView>& views,
                    const VideoArgs& args) {
  nlohmann::json list = nlohmann::json::array();
  for (const video::SpaceTimeView& view : views) {
    const Intrinsics& k = view.camera.intrinsics();
    const Eigen::Matrix4d pose = view.camera.world_from_cam().matrix();
    list.push_back({{"time", view.time_s},
                    {"intrinsics", {k.width, k.height, k.fx, k.fy, k.cx, k.cy}},
                    {"world_from_cam", std::vector<double>(pose.data(), pose.data() + 16)}});
  }
  const std::string text =
      nlohmann::json({{"method", args.method}, {"between", args.between}, {"views", list}})
          .dump(1) +
      "\n";
  if (fs::exists(path)) {
    std::ifstream file(path);
    const std::string earlier((std::istreambuf_iterator<char>(file)), {});
    CheckInput(earlier == text,
               "{}: the frames there show other views or another renderer; choose another -o or "
               "delete {}",
               path, fs::path(path).parent_path().string());
    return;
  }
  WriteFileAtomically(path, text);
}

// OUT/frames/NNNN.png for every wanted view, those already there kept, and OUT/novel.mp4.
void WriteNovelVideo(Session& s, const VideoArgs& args, const FieldSteps& steps,
                     const std::vector<video::SpaceTimeView>& views,
                     const std::vector<std::string>& inputs) {
  video::NovelVideoOptions options;
  options.render.method = render::ParseFieldMethod(args.method);
  options.sampling = video::ParseStepSampling(args.between);
  options.redraw_moved = args.redraw_moved;
  video::NovelVideoRenderer renderer(steps, options);
  // Every time checked before anything is rendered.
  for (const video::SpaceTimeView& view : views)
    video::StepsAt(steps, view.time_s, options.sampling);
  const std::string frames_dir = s.Path("frames");
  PrepareOutputDir(frames_dir, inputs);
  CheckSameViews(JoinPath(frames_dir, "views.json"), views, args);
  const std::array<int, 2> range =
      ParseRange(args.frames.empty() ? ":" : args.frames, int(views.size()), "--frames");
  const std::string video_path = s.Path("novel.mp4");
  CheckNotAnInput(video_path, inputs);
  std::vector<std::string> paths;
  for (std::size_t i = 0; i < views.size(); ++i) {
    paths.push_back(JoinPath(frames_dir, fmt::format("{:04d}.png", i)));
    CheckNotAnInput(paths.back(), inputs);
  }
  int rendered = 0;
  double redrawn = 0;
  std::int64_t no_data = 0, pixels = 0;
  const auto start = std::chrono::steady_clock::now();
  {
    Progress progress("render: frames", range[1] - range[0]);
    for (int i = range[0]; i < range[1]; ++i) {
      if (!fs::exists(paths[i])) {
        const render::FieldRendering rendering = renderer.Render(views[i]);
        WriteImage(paths[i], render::U8FromUnit(rendering.color));
        for (int y = 0; y < rendering.no_data.height(); ++y)
          for (int x = 0; x < rendering.no_data.width(); ++x) no_data += rendering.no_data.at(x, y);
        pixels += std::int64_t(rendering.no_data.width()) * rendering.no_data.height();
        ++rendered;
        redrawn += renderer.last_redrawn_fraction();
      }
      progress.Advance();
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "%s: frames %d to %d (%d rendered now by %s, %.1f ms each, %.1f%% of the pixels drawn, "
      "%.2f%% no data)\n",
      frames_dir.c_str(), range[0], range[1] - 1, rendered, render::ToString(options.render.method),
      rendered ? 1000 * seconds / rendered : 0.0, rendered ? 100 * redrawn / rendered : 0.0,
      pixels ? 100.0 * double(no_data) / double(pixels) : 0.0);
  // The video once every frame is there (a range of a longer job leaves it to the last job).
  for (const std::string& path : paths)
    if (!fs::exists(path)) return;
  std::vector<ImageU8> frames;
  for (const std::string& path : paths) frames.push_back(ReadImageRgb(path));
  WriteMp4(video_path, frames, args.fps > 0 ? args.fps : steps.fps);
  std::printf("%s: %zu frames\n", video_path.c_str(), frames.size());
}

void RunDepth(const VideoArgs& args) {
  Session s = Open(args);
  FieldPlan plan = PlanFields(s, args);
  const std::array<int, 2> range = StepRange(args, plan.writer->timeline());
  // The stereo-motion check of a step reads the fields of its neighbours too.
  WriteFields(s, plan, WithNeighbours(range, plan.steps));
  WriteDepth(s, args, plan.steps, range);
}

void RunRender(const VideoArgs& args) {
  Session s = Open(args);
  const FieldSteps steps = ReadFieldSteps(JoinPath(s.Path("field"), "steps.json"));
  // The rectified views' intrinsics, from the first step written.
  const auto written = std::find_if(steps.steps.begin(), steps.steps.end(),
                                    [](const FieldStep& k) { return fs::exists(k.transforms); });
  CheckInput(written != steps.steps.end(),
             "{}: no time step has a field yet (run `rayset video "
             "field` or `rayset video run`)",
             s.Path("field"));
  std::vector<std::string> inputs = {args.rig};
  const std::vector<video::SpaceTimeView> views =
      WantedViews(args, ReadTransforms(written->transforms).intrinsics, &inputs);
  WriteNovelVideo(s, args, steps, views, inputs);
}

void RunAll(const VideoArgs& args) {
  Session s = Open(args);
  FieldPlan plan = PlanFields(s, args);
  std::vector<std::string> inputs = {args.rig};
  const std::vector<video::SpaceTimeView> views =
      WantedViews(args, plan.writer->rectified(), &inputs);
  const std::array<int, 2> needed =
      StepsOfViews(plan.steps, views, video::ParseStepSampling(args.between));
  const bool depth = render::NeedsDisparities(render::ParseFieldMethod(args.method));
  WriteFields(s, plan, depth ? WithNeighbours(needed, plan.steps) : needed);
  if (depth) WriteDepth(s, args, plan.steps, needed);
  WriteNovelVideo(s, args, plan.steps, views, inputs);
}

void AddCommon(CLI::App* cmd, VideoArgs& args, bool output) {
  cmd->add_option("RIG", args.rig, "The rig (RIG.json)")->required();
  if (output) cmd->add_option("-o,--output", args.output_dir, "Output folder")->required();
  AddThreadsOption(cmd, &args.threads);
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
      ->check(CLI::IsMember({"matches", "vanishing", "auto"}))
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
      ->check(CLI::Range(8, kMaxFrames))
      ->capture_default_str();
}

void AddStepOptions(CLI::App* cmd, VideoArgs& args) {
  cmd->add_option("--time", args.time_s, "Only the time step nearest this rig time (s)");
  cmd->add_option("--frames", args.frames,
                  "Time steps A to B - 1 (A:B; default all): ranges split a recording into "
                  "jobs, and steps already written are kept");
}

void AddDepthOptions(CLI::App* cmd, VideoArgs& args) {
  cmd->add_option("--min-disp", args.range.min,
                  "Smallest disparity searched, px (auto: from sparse matches in each step)")
      ->capture_default_str();
  cmd->add_option("--max-disp", args.range.max,
                  "Largest disparity searched, px (auto: from sparse matches in each step)")
      ->capture_default_str();
  cmd->add_flag("--no-stereo-motion", args.no_stereo_motion,
                "Per-frame matching only: no check of the disparities across time");
}

void AddRenderOptions(CLI::App* cmd, VideoArgs& args) {
  cmd->add_option("--cameras", args.cameras,
                  "Wanted views: a transforms.json in the rig frame, each frame with a 'time' "
                  "(s on the rig clock)");
  cmd->add_option("--path", args.path,
                  "A path instead: keyframes (a transforms.json, each frame with a 'time'), "
                  "interpolated smoothly in space and linearly in time");
  cmd->add_option("--path-frames", args.path_frames, "Frames along a --path")
      ->check(CLI::Range(2, kMaxFrames))
      ->capture_default_str();
  cmd->add_option("--frames", args.frames,
                  "Only output frames A to B - 1 (A:B); frames already written are kept");
  cmd->add_option("--method", args.method, "Renderer")
      ->check(CLI::IsMember({"linear", "drlf", "sweep", "color", "disparity", "combined"}))
      ->capture_default_str();
  cmd->add_option("--between", args.between,
                  "A time between two steps: the nearer step, or both blended")
      ->check(CLI::IsMember({"nearest", "blend"}))
      ->capture_default_str();
  cmd->add_flag("--redraw-moved", args.redraw_moved,
                "A still camera redraws only the pixels that can see a change since its last "
                "frame (7.2.2; pays where little of the picture moves)");
  AddFpsOption(cmd, &args.fps, "Frame rate of novel.mp4 (default: the rig's)")->default_str("");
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
  AddStepOptions(field, *args);
  field->callback([args] { RunField(*args); });

  CLI::App* depth = cmd->add_subcommand(
      "depth",
      "Disparity maps of every time step's field (6.5.4), checked across time (stereo-motion, "
      "7.2.1): OUT/field/NNNN/disparity/*.pfm, named by OUT/field/NNNN/transforms.json");
  AddCommon(depth, *args, true);
  AddCalibrationOptions(depth, *args);
  AddRectifyOptions(depth, *args);
  AddSyncOptions(depth, *args);
  AddStepOptions(depth, *args);
  AddDepthOptions(depth, *args);
  depth->callback([args] { RunDepth(*args); });

  CLI::App* render = cmd->add_subcommand(
      "render",
      "Novel views of the dynamic scene (6.5.5) for wanted cameras with times, or along a path "
      "in space and time: OUT/frames/NNNN.png and OUT/novel.mp4");
  AddCommon(render, *args, true);
  AddRenderOptions(render, *args);
  render->callback([args] { RunRender(*args); });

  CLI::App* run = cmd->add_subcommand(
      "run",
      "Everything from the videos to the novel video: calibrate, rectify, sync, field and depth "
      "of the time steps the wanted views need, render");
  AddCommon(run, *args, true);
  AddCalibrationOptions(run, *args);
  AddRectifyOptions(run, *args);
  AddSyncOptions(run, *args);
  AddDepthOptions(run, *args);
  AddRenderOptions(run, *args);
  run->callback([args] { RunAll(*args); });
}

}  // namespace rayset::cli

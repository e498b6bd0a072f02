// The disparities of a field over time against the ray tracer's truth: per-frame matching
// (6.5.4) and the same with the stereo-motion check (7.2.1), on the built-in scene's moving
// objects filmed by an ideal 3x3 rig (synchronised, undistorted, rectified).
#include "rayset/video/step_disparities.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "rayset/core/io/image_io.h"
#include "rayset/core/io/pfm.h"
#include "rayset/core/io/transforms.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/camera_rig.h"
#include "rayset/scene/default_scene.h"

namespace rayset::video {
namespace {
namespace fs = std::filesystem;

constexpr int kSteps = 5;
constexpr double kFps = 15;
constexpr double kBeginS = 2.0;

// An ideal rig's field over time under `dir`: OUT/field/NNNN as `rayset video field` writes
// it, and the true disparity of every view, [step][view] in frame order.
struct IdealRig {
  capture::FieldSteps steps;
  std::vector<std::vector<ImageF>> truth;
};

IdealRig FilmIdealRig(const fs::path& dir) {
  scene::DefaultSceneOptions scene_options;
  scene_options.moving = true;
  scene::SceneSetup setup = scene::MakeDefaultScene(scene_options);
  scene::CameraRigOptions rig_options;
  rig_options.cols = rig_options.rows = 3;
  rig_options.width = 160;
  rig_options.height = 120;
  rig_options.focal_px = 150;
  rig_options.spacing_m = 0.1;
  rig_options.target = setup.view_target;
  rig_options.distance_m = setup.view_distance_m;
  const scene::CameraRig rig = scene::MakeCameraRig(rig_options);
  const scene::ShadingOptions shading;

  IdealRig out;
  out.steps.fps = kFps;
  out.steps.begin_s = kBeginS;
  for (int k = 0; k < kSteps; ++k) {
    const double time_s = kBeginS + k / kFps;
    setup.scene.SetTime(time_s);
    const fs::path step_dir = dir / "field" / fmt::format("{:04d}", k);
    fs::create_directories(step_dir / "images");
    CameraSet field;
    field.base_dir = step_dir.string();
    field.intrinsics = rig.cameras[0].intrinsics();
    field.field = rig.surface;
    out.truth.emplace_back();
    for (std::size_t v = 0; v < rig.cameras.size(); ++v) {
      const scene::RenderedView view =
          scene::RenderPinhole(setup.scene, rig.cameras[v], shading, "", 2);
      CameraFrame frame;
      frame.camera = rig.cameras[v];
      frame.grid = rig.grid[v];
      frame.image_path =
          (step_dir / "images" / fmt::format("c{}_r{}.png", rig.grid[v][0], rig.grid[v][1]))
              .string();
      WriteImage(frame.image_path, LinearToSrgb8(view.color));
      field.frames.push_back(frame);
      ImageF truth(view.depth_z.width(), view.depth_z.height(), 1);
      for (int y = 0; y < truth.height(); ++y)
        for (int x = 0; x < truth.width(); ++x)
          truth.at(x, y) = float(rig_options.focal_px * rig.baseline_m / view.depth_z.at(x, y));
      out.truth.back().push_back(std::move(truth));
    }
    const std::string transforms = (step_dir / "transforms.json").string();
    WriteTransforms(transforms, field);
    out.steps.steps.push_back({k, time_s, {}, transforms});
  }
  return out;
}

struct Scores {
  double density = 0, error = 0, flicker = 0;
};

// Over the inner steps 1 … kSteps − 2 (both neighbours present): density (given among pixels
// with a true disparity), error (share of the given that are off by more than 1 px), flicker
// (the mean change of a given disparity from one step to the next where the truth does not
// change).
Scores Score(const IdealRig& rig) {
  std::int64_t known = 0, given = 0, wrong = 0, still = 0;
  double change = 0;
  std::vector<ImageF> previous;
  for (int k = 1; k < kSteps - 1; ++k) {
    const CameraSet set = ReadTransforms(rig.steps.steps[k].transforms);
    std::vector<ImageF> maps;
    for (std::size_t v = 0; v < set.frames.size(); ++v) {
      maps.push_back(ReadPfm(set.frames[v].disparity_path));
      const ImageF& d = maps.back();
      const ImageF& gt = rig.truth[k][v];
      for (int y = 0; y < d.height(); ++y)
        for (int x = 0; x < d.width(); ++x) {
          if (!std::isfinite(gt.at(x, y))) continue;
          ++known;
          if (!std::isfinite(d.at(x, y))) continue;
          ++given;
          wrong += std::abs(d.at(x, y) - gt.at(x, y)) > 1;
          if (k > 1 && std::abs(gt.at(x, y) - rig.truth[k - 1][v].at(x, y)) < 1e-3f &&
              std::isfinite(previous[v].at(x, y))) {
            ++still;
            change += std::abs(d.at(x, y) - previous[v].at(x, y));
          }
        }
    }
    previous = std::move(maps);
  }
  return {double(given) / double(known), double(wrong) / double(given),
          still ? change / double(still) : 0};
}

TEST(StepDisparities, StereoMotionRemovesErrorsThatPerFrameMatchingMakes) {
  const fs::path dir = fs::path(testing::TempDir()) / "step_disparities_test";
  fs::remove_all(dir);
  const IdealRig rig = FilmIdealRig(dir);

  StepDisparityOptions options;
  options.stereo_motion = false;
  for (int k = 1; k < kSteps - 1; ++k) FinishStep(rig.steps, k, options);
  const Scores per_frame = Score(rig);

  // The same matches, checked across time.
  for (int k = 1; k < kSteps - 1; ++k) {
    EXPECT_TRUE(StepHasDisparities(rig.steps, k));
    for (const auto& file : fs::directory_iterator(
             fs::path(rig.steps.steps[k].transforms).parent_path() / "disparity"))
      fs::remove(file.path());
    EXPECT_FALSE(StepHasDisparities(rig.steps, k));
  }
  options.stereo_motion = true;
  int removed = 0, added = 0;
  for (int k = 1; k < kSteps - 1; ++k) {
    const StepDisparityReport report = FinishStep(rig.steps, k, options);
    EXPECT_FALSE(report.matched_now) << "step " << k << " was matched again";
    removed += report.removed;
    added += report.added;
  }
  const Scores motion = Score(rig);
  std::printf(
      "per-frame matching: density %.3f, error %.4f, flicker %.3f px\n"
      "with stereo-motion: density %.3f, error %.4f, flicker %.3f px (%d removed, %d added)\n",
      per_frame.density, per_frame.error, per_frame.flicker, motion.density, motion.error,
      motion.flicker, removed, added);
  // The check removes matches that time contradicts and adds candidates it confirms: more
  // disparities, and no more of them wrong. (On this ideal rig per-frame matching is already
  // right at 99.85 % of its pixels; issue 20's 30 % fewer errors is not reached, and the added
  // pixels flicker a little more: docs/novel_video.md.)
  EXPECT_GT(removed, 0);
  EXPECT_GT(added, 0);
  EXPECT_GE(motion.density, per_frame.density);
  EXPECT_LE(motion.error, per_frame.error);
  EXPECT_LT(motion.flicker, 0.05);
}

}  // namespace
}  // namespace rayset::video

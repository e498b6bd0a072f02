#include "rayset/video/step_disparities.h"

#include <cmath>
#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/pfm.h"
#include "rayset/core/io/transforms.h"
#include "rayset/render/camera_field_views.h"

namespace rayset::video {
namespace {
namespace fs = std::filesystem;

// The files of one step, per frame of its transforms.json in the file's order.
struct StepFiles {
  CameraSet set;
  std::string transforms;
  std::vector<std::string> matched, candidates, disparity;
};

StepFiles FilesOf(const capture::FieldSteps& steps, int step) {
  CheckInput(step >= 0 && step < int(steps.steps.size()), "time step {} is outside [0, {})", step,
             steps.steps.size());
  StepFiles files;
  files.transforms = steps.steps[step].transforms;
  CheckInput(fs::exists(files.transforms),
             "{}: time step {} has no field (run `rayset video field` for it first)",
             files.transforms, step);
  files.set = ReadTransforms(files.transforms);
  const fs::path dir = fs::path(files.transforms).parent_path();
  for (std::size_t f = 0; f < files.set.frames.size(); ++f) {
    const CameraFrame& frame = files.set.frames[f];
    CheckInput(frame.grid.has_value(), "{}: frame {} has no grid cell", files.transforms, f);
    const std::string name = fmt::format("c{}_r{}", (*frame.grid)[0], (*frame.grid)[1]);
    files.matched.push_back((dir / "matching" / (name + ".pfm")).string());
    files.candidates.push_back((dir / "matching" / (name + "_candidates.pfm")).string());
    files.disparity.push_back((dir / "disparity" / (name + ".pfm")).string());
  }
  return files;
}

bool AllExist(const std::vector<std::string>& paths) {
  for (const std::string& path : paths)
    if (!fs::exists(path)) return false;
  return true;
}

void CreateFolderOf(const std::string& path) {
  std::error_code error;
  fs::create_directories(fs::path(path).parent_path(), error);
  CheckInput(!error, "{}: cannot create ({})", fs::path(path).parent_path().string(),
             error.message());
}

double FiniteShare(const std::vector<ImageF>& maps) {
  std::int64_t finite = 0, all = 0;
  for (const ImageF& map : maps)
    for (int y = 0; y < map.height(); ++y)
      for (int x = 0; x < map.width(); ++x) {
        finite += std::isfinite(map.at(x, y));
        ++all;
      }
  return all > 0 ? double(finite) / double(all) : 0;
}

// One step's pictures and matches, per frame in the file's order.
struct StepMatches {
  std::vector<ImageU8> images;
  std::vector<ImageF> matched, candidates;
};

StepMatches ReadMatches(const StepFiles& files) {
  StepMatches m;
  for (std::size_t f = 0; f < files.set.frames.size(); ++f) {
    m.images.push_back(ReadImageRgb(files.set.frames[f].image_path));
    m.matched.push_back(ReadPfm(files.matched[f]));
    m.candidates.push_back(ReadPfm(files.candidates[f]));
  }
  return m;
}

}  // namespace

bool MatchStep(const capture::FieldSteps& steps, int step, const StepDisparityOptions& options) {
  const StepFiles files = FilesOf(steps, step);
  if (AllExist(files.matched) && AllExist(files.candidates)) return false;
  const render::CameraField field = render::LoadCameraField(files.transforms);
  render::FieldDisparityOptions matching = options.matching;
  matching.multiview.fill = true;
  const render::FieldDisparities result = render::ComputeFieldDisparities(field, matching);
  for (std::size_t f = 0; f < files.set.frames.size(); ++f) {
    const auto [col, row] = field.layout().grid[f];
    const std::size_t view = std::size_t(row) * field.columns() + col;
    CreateFolderOf(files.matched[f]);
    WritePfm(files.matched[f], result.matched_px[view]);
    WritePfm(files.candidates[f], result.disparity_px[view]);
  }
  return true;
}

bool StepHasDisparities(const capture::FieldSteps& steps, int step) {
  if (step < 0 || step >= int(steps.steps.size()) || !fs::exists(steps.steps[step].transforms))
    return false;
  const CameraSet set = ReadTransforms(steps.steps[step].transforms);
  for (const CameraFrame& frame : set.frames)
    if (frame.disparity_path.empty() || !fs::exists(frame.disparity_path)) return false;
  return true;
}

StepDisparityReport FinishStep(const capture::FieldSteps& steps, int step,
                               const StepDisparityOptions& options) {
  StepDisparityReport report;
  report.step = step;
  report.matched_now = MatchStep(steps, step, options);
  StepFiles files = FilesOf(steps, step);
  const StepMatches own = ReadMatches(files);

  std::vector<StepMatches> neighbours;
  if (options.stereo_motion)
    for (const int k : {step - 1, step + 1}) {
      if (k < 0 || k >= int(steps.steps.size())) continue;
      MatchStep(steps, k, options);
      neighbours.push_back(ReadMatches(FilesOf(steps, k)));
    }

  std::vector<ImageF> maps;
  for (std::size_t f = 0; f < files.set.frames.size(); ++f) {
    std::vector<TemporalNeighbour> partners;
    for (const StepMatches& n : neighbours) {
      CheckInput(n.images.size() == own.images.size(),
                 "{}: the neighbouring time steps have {} views, this one {}", files.transforms,
                 n.images.size(), own.images.size());
      partners.push_back({&n.images[f], &n.matched[f]});
    }
    StereoMotionResult checked =
        CheckWithMotion(own.images[f], own.matched[f], own.candidates[f], partners, options.motion);
    report.removed += checked.removed;
    report.added += checked.added;
    maps.push_back(std::move(checked.disparity_px));
  }
  for (std::size_t f = 0; f < files.set.frames.size(); ++f) {
    CreateFolderOf(files.disparity[f]);
    WritePfm(files.disparity[f], maps[f]);
    files.set.frames[f].disparity_path = files.disparity[f];
  }
  WriteTransforms(files.transforms, files.set);
  report.matched_fraction = FiniteShare(own.matched);
  report.given_fraction = FiniteShare(maps);
  return report;
}

}  // namespace rayset::video

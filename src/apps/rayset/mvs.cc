// rayset mvs: reliability-based multi-view matching (§5.3.2) of a planar camera field, a
// disparity map for every view.
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "apps/rayset/cli_util.h"
#include "apps/rayset/stereo_options.h"
#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/pfm.h"
#include "rayset/core/io/transforms.h"
#include "rayset/core/parallel.h"
#include "rayset/stereo/multiview_matching.h"
#include "rayset/stereo/view_warps.h"

namespace rayset::cli {
namespace {
namespace fs = std::filesystem;

struct MvsArgs {
  std::string field, output_dir;
  stereo::MultiviewMatchingOptions options;
  bool vertical = false, no_fill = false;
  int threads = 0;
};

// The frames' grid cells must agree with the lattice the camera centres form (up to a shift);
// frames without a cell get it from the lattice.
void CheckGrid(CameraSet& field, const stereo::ViewWarps& warps, const std::string& path) {
  int min_col = 0, min_row = 0;
  for (int s = 0; s < warps.num_views(); ++s) {
    min_col = std::min(min_col, warps.position(s)[0]);
    min_row = std::min(min_row, warps.position(s)[1]);
  }
  std::optional<std::array<int, 2>> shift;
  for (int s = 0; s < warps.num_views(); ++s) {
    CameraFrame& frame = field.frames[s];
    const stereo::PixelIndex& o = warps.position(s);
    if (!frame.grid) {
      frame.grid = std::array<int, 2>{o[0] - min_col, o[1] - min_row};
      continue;
    }
    const std::array<int, 2> d = {(*frame.grid)[0] - o[0], (*frame.grid)[1] - o[1]};
    if (!shift) shift = d;
    CheckInput(*shift == d,
               "{}: frame {} has grid [{}, {}] but its camera centre sits at column {}, row {} "
               "of the field's lattice",
               path, s, (*frame.grid)[0], (*frame.grid)[1], o[0] + (*shift)[0], o[1] + (*shift)[1]);
  }
}

void RunMvs(const MvsArgs& args) {
  CameraSet field = ReadTransforms(args.field);
  CheckInput(field.frames.size() >= 2, "{}: a camera field needs at least 2 frames, it has {}",
             args.field, field.frames.size());
  CheckInput(!field.field || field.field->kind == FieldSurfaceSpec::Kind::kPlane,
             "{}: mvs needs a planar camera field, this one is cylindrical", args.field);
  std::vector<PinholeCamera> cameras;
  for (const CameraFrame& frame : field.frames) cameras.push_back(frame.camera);
  stereo::PlanarFieldLattice lattice;
  try {
    lattice = stereo::PlanarFieldLatticeFromCameras(cameras);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: not a planar grid: {}", args.field, e.what()));
  }
  CheckGrid(field, lattice.warps, args.field);

  const std::vector<std::string> inputs = CameraSetFiles(args.field, field);
  std::vector<ImageU8> images;
  for (std::size_t s = 0; s < field.frames.size(); ++s) {
    const CameraFrame& frame = field.frames[s];
    CheckInput(fs::is_regular_file(frame.image_path), "{}: frame {}'s image {} does not exist",
               args.field, s, frame.image_path);
    images.push_back(ReadImageRgb(frame.image_path));
    CheckInput(images.back().width() == lattice.warps.width() &&
                   images.back().height() == lattice.warps.height(),
               "{}: frame {}'s image {} is {}x{} but the camera is {}x{}", args.field, s,
               frame.image_path, images.back().width(), images.back().height(),
               lattice.warps.width(), lattice.warps.height());
  }
  stereo::MultiviewMatchingOptions options = args.options;
  options.vertical_pairs = args.vertical;
  options.fill = !args.no_fill;
  options.Check(lattice.warps.width(), lattice.warps.height());
  SetNumThreads(args.threads);

  // Every output path is checked before anything is written.
  PrepareOutputDir(args.output_dir, inputs);
  const std::string image_dir = JoinPath(args.output_dir, "images");
  const std::string transforms = JoinPath(args.output_dir, "transforms.json");
  CheckNotAnInput(transforms, inputs);
  std::vector<std::string> image_copies, maps;
  for (std::size_t s = 0; s < field.frames.size(); ++s) {
    const std::string ext = fs::path(field.frames[s].image_path).extension().string();
    image_copies.push_back(JoinPath(image_dir, fmt::format("{:04d}{}", s, ext)));
    maps.push_back(JoinPath(args.output_dir, fmt::format("{:04d}_disparity.pfm", s)));
    CheckNotAnInput(image_copies.back(), inputs);
    CheckNotAnInput(maps.back(), inputs);
  }

  const auto start = std::chrono::steady_clock::now();
  const stereo::MultiviewResult result = stereo::MatchMultiview(images, lattice.warps, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  PrepareOutputDir(image_dir, inputs);
  std::int64_t matched = 0, given = 0;
  for (std::size_t s = 0; s < field.frames.size(); ++s) {
    std::error_code error;
    fs::copy_file(field.frames[s].image_path, image_copies[s], fs::copy_options::overwrite_existing,
                  error);
    CheckInput(!error, "{}: cannot copy {} ({})", image_copies[s], field.frames[s].image_path,
               error.message());
    WritePfm(maps[s], result.disparity_px[s]);
    field.frames[s].image_path = image_copies[s];
    field.frames[s].disparity_path = maps[s];
    for (int y = 0; y < lattice.warps.height(); ++y)
      for (int x = 0; x < lattice.warps.width(); ++x) {
        matched += std::isfinite(result.matched_px[s].at(x, y));
        given += std::isfinite(result.disparity_px[s].at(x, y));
      }
  }
  field.base_dir = args.output_dir;
  WriteTransforms(transforms, field);

  for (const stereo::StageReport& stage : result.stages)
    std::printf("stage lambda=%g: %d iterations, %lld matches in all views\n",
                stage.discontinuity_cost, stage.iterations, static_cast<long long>(stage.matches));
  const double pixels =
      double(lattice.warps.width()) * lattice.warps.height() * double(field.frames.size());
  std::printf(
      "%s: %zu disparity maps from %d pairs (%.1f%% of pixels matched, %.1f%% given, %.2f s); "
      "disparity in pixels between horizontally adjacent cameras (baseline %.4g)\n",
      transforms.c_str(), field.frames.size(), result.num_pairs, 100 * double(matched) / pixels,
      100 * double(given) / pixels, seconds, lattice.baseline);
}

}  // namespace

void AddMvs(CLI::App& app) {
  auto args = std::make_shared<MvsArgs>();
  stereo::MultiviewMatchingOptions& o = args->options;
  o.cost.min_disparity = 0;
  o.cost.max_disparity = 31;
  CLI::App* cmd = app.add_subcommand(
      "mvs",
      "Reliability-based multi-view matching of a planar camera field: DIR/NNNN_disparity.pfm "
      "for every view (px between horizontally adjacent cameras, +inf where no value), "
      "DIR/images/, and DIR/transforms.json naming them");
  cmd->add_option("FIELD", args->field, "Camera field (transforms.json)")->required();
  cmd->add_option("-o,--output", args->output_dir, "Output folder")->required();
  AddMatchingOptions(cmd, o);
  cmd->add_flag("--vertical", args->vertical,
                "Also pair each view with its neighbours above and below (default: left and "
                "right only)");
  cmd->add_flag("--no-fill", args->no_fill,
                "Leave pixels without a confirmed match at +inf (no median filling)");
  cmd->add_option("--fill-radius", o.fill_radius, "Radius of the median filter's window")
      ->capture_default_str();
  AddThreadsOption(cmd, &args->threads);
  cmd->callback([args] { RunMvs(*args); });
}

}  // namespace rayset::cli

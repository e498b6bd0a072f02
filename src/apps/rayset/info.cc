// rayset info PATH: where a dataset or a rayset stands in the taxonomy of chapter 3 — its
// dimension and continuity (Fig. 3-1), its class (Fig. 3-2), the reconstruction families that
// apply (Fig. 3-4) and the rendering techniques (Fig. 3-3).
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <utility>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "apps/rayset/subcommands.h"
#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/io/transforms.h"
#include "rayset/core/taxonomy.h"
#include "rayset/raysets/occm_file.h"
#include "rayset/raysets/perspective.h"
#include "rayset/raysets/rayset_file.h"

namespace rayset::cli {
namespace {

namespace fs = std::filesystem;

void PrintTaxonomy(const Taxonomy& taxonomy) { std::fputs(Describe(taxonomy).c_str(), stdout); }

void InfoContainer(const std::string& path) {
  const raysets::RaysetFileInfo info = raysets::ReadRaysetFileInfo(path);
  fmt::print("{}: rayset container, format version {}\n", path, info.version);
  fmt::print("rayset: {}, {} samples\n", info.rayset->type(), info.num_samples);
  for (const LatticeAxis& axis : info.rayset->lattice().axes())
    fmt::print("  axis {}: {} samples from {} in steps of {}{}\n", axis.name, axis.count,
               axis.first, axis.step, axis.periodic ? ", periodic" : "");
  std::string channels;
  for (const raysets::RaysetFileChannel& c : info.channels)
    channels += fmt::format("{}{} ({})", channels.empty() ? "" : ", ", c.name, c.components);
  fmt::print("attributes: {}\n", channels.empty() ? "none" : channels);
  PrintTaxonomy(info.rayset->taxonomy());
}

// An .occm file (4.1, docs/formats.md): read and verified whole (checksum included), then
// described: its lattice, depth codes, bounding cylinder, how many rays meet the object and how
// many of those cover only part of their cell.
void InfoOccm(const std::string& path) {
  const raysets::Occm occm = raysets::ReadOccm(path);
  const raysets::OccmRayset& rayset = occm.rayset();
  const raysets::OccmSize& size = occm.size();
  const raysets::OccmCylinder& cylinder = rayset.cylinder();
  std::int64_t hits = 0, partial = 0;
  for (int j = 0; j < size.angles; ++j) {
    for (int i = 0; i < size.mosaics; ++i) {
      for (int k = 0; k < size.rows; ++k) {
        hits += occm.depth_code(i, j, k) != 0;
        partial += occm.coverage(i, j, k) != 0 && occm.coverage(i, j, k) != 255;
      }
    }
  }
  fmt::print("{}: object centred concentric mosaics (4.1), {} bytes\n", path, fs::file_size(path));
  fmt::print(
      "size: {} mosaics x {} angles x {} rows = {} rays, sRGB colour, {}-bit depth (Eq. 4-2)\n",
      size.mosaics, size.angles, size.rows, size.samples(), occm.depth_bits());
  const Vec3 center = cylinder.world_from_cylinder.translation();
  const Vec3 axis = cylinder.world_from_cylinder.linear().col(2);
  fmt::print(
      "bounding cylinder: radius {:.6g} m, height {:.6g} m, centre ({:.6g}, {:.6g}, {:.6g}), axis "
      "({:.4g}, {:.4g}, {:.4g})\n",
      cylinder.radius_m, cylinder.height_m, center.x(), center.y(), center.z(), axis.x(), axis.y(),
      axis.z());
  fmt::print("spacing: radial {:.4g} m, angular {:.4g} deg, vertical {:.4g} m\n",
             rayset.radius_step_m(), rayset.angle_step_rad() * 180 / 3.14159265358979323846,
             rayset.row_step_m());
  fmt::print("rays meeting the object: {} ({:.1f} %)\n", hits,
             100.0 * double(hits) / double(std::max<std::int64_t>(size.samples(), 1)));
  fmt::print("of them covering part of their cell (silhouette samples): {}\n", partial);
  PrintTaxonomy(rayset.taxonomy());
}

void InfoImage(const std::string& path) {
  const ImageU8 image = ReadImageRgb(path);
  fmt::print(
      "{}: a single image, {}x{}: a perspective image (Eq. 3-4), its support given by the "
      "camera's intrinsics and pose\n",
      path, image.width(), image.height());
  PrintTaxonomy(raysets::PerspectiveImage::ClassTaxonomy());
}

// A set of perspective images: the frame index and the pixel (s, t), discontinuous across
// frames (Fig. 3-1).
Taxonomy CameraSetTaxonomy() {
  return {3,
          false,
          {"discontinuous rayset: a set of perspective images"},
          {ReconstructionFamily::kDepthWarping, ReconstructionFamily::kTextureMapping,
           ReconstructionFamily::kSceneMorphing},
          {"backward", "forward"}};
}

// A captured camera field (Eqs. 6-1 to 6-3): (u, v) the camera's grid cell, (s, t) its pixel.
// The cameras sit at grid cells only, so S is discontinuous in (u, v) and continuous in (s, t);
// camera field rendering searches backwards along the testing ray (section 3.3.2).
Taxonomy CameraFieldTaxonomy(const FieldSurfaceSpec& surface) {
  const bool plane = surface.kind == FieldSurfaceSpec::Kind::kPlane;
  return {4,
          false,
          {"camera field",
           plane ? "planar camera field (Eq. 6-2)" : "cylindrical camera field (Eq. 6-3)"},
          {ReconstructionFamily::kPlenopticSampling, ReconstructionFamily::kDepthWarping},
          {"backward"}};
}

std::string DescribeGrid(const CameraSet& set) {
  std::set<std::pair<int, int>> cells;
  int cols = 0, rows = 0;
  std::size_t with_grid = 0;
  for (const CameraFrame& frame : set.frames) {
    if (!frame.grid) continue;
    ++with_grid;
    cells.insert({(*frame.grid)[0], (*frame.grid)[1]});
    cols = std::max(cols, (*frame.grid)[0] + 1);
    rows = std::max(rows, (*frame.grid)[1] + 1);
  }
  if (with_grid == 0) return "no frame names its grid cell (rayset.grid)";
  std::string text = fmt::format("grid {}x{} (columns x rows), {} of {} cells filled", cols, rows,
                                 cells.size(), std::int64_t(cols) * rows);
  if (cells.size() != with_grid) text += ", some cells named twice";
  if (with_grid != set.frames.size())
    text += fmt::format(", {} frames without a cell", set.frames.size() - with_grid);
  return text;
}

void InfoTransforms(const std::string& path) {
  const CameraSet set = ReadTransforms(path);
  std::size_t distorted = 0;
  for (const CameraFrame& frame : set.frames)
    distorted += frame.camera.intrinsics().has_distortion() ? 1 : 0;
  if (set.field) {
    const bool plane = set.field->kind == FieldSurfaceSpec::Kind::kPlane;
    fmt::print("{}: a camera field of {} cameras on a {} support surface; {}\n", path,
               set.frames.size(), plane ? "planar" : "cylindrical", DescribeGrid(set));
    if (!plane)
      fmt::print("cylinder: radius {}, cameras facing {}\n", set.field->radius,
                 set.field->facing_inward ? "inward" : "outward");
    fmt::print(
        "S(u, v, s, t): discontinuous in the grid cell (u, v), continuous in the pixel "
        "(s, t)\n");
    PrintTaxonomy(CameraFieldTaxonomy(*set.field));
  } else {
    fmt::print("{}: a set of {} perspective images (no rayset camera_field block)\n", path,
               set.frames.size());
    PrintTaxonomy(CameraSetTaxonomy());
    fmt::print("each frame is a perspective image (Eq. 3-4):\n");
    PrintTaxonomy(raysets::PerspectiveImage::ClassTaxonomy());
  }
  if (distorted > 0)
    fmt::print(
        "lens distortion: {} of {} frames; undistort them before use as perspective "
        "images\n",
        distorted, set.frames.size());
}

void RunInfo(const std::string& input) {
  std::error_code error;
  CheckInput(fs::exists(input, error), "{}: no such file", input);
  std::string path = input;
  if (fs::is_directory(path, error)) {
    path = (fs::path(input) / "transforms.json").string();
    CheckInput(fs::is_regular_file(path, error), "{}: a folder without a transforms.json", input);
  }
  if (raysets::HasRaysetFileMagic(path)) return InfoContainer(path);
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (raysets::HasOccmMagic(path) || extension == ".occm") return InfoOccm(path);
  if (extension == ".json") return InfoTransforms(path);
  try {
    InfoImage(path);
  } catch (const InputError&) {
    throw InputError(fmt::format(
        "{}: not a rayset container, a transforms.json or an image OpenCV can read", path));
  }
}

}  // namespace

void AddInfo(CLI::App& app) {
  CLI::App* info = app.add_subcommand(
      "info", "Where a rayset or dataset stands in the rayset taxonomy (chapter 3)");
  auto path = std::make_shared<std::string>();
  info->add_option(
          "PATH", *path,
          "A rayset container, an .occm file, a single image, a transforms.json or a folder "
          "holding one")
      ->required();
  info->callback([path] { RunInfo(*path); });
}

}  // namespace rayset::cli

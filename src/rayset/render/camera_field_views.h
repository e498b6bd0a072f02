#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "rayset/core/camera.h"
#include "rayset/core/image.h"
#include "rayset/core/io/transforms.h"
#include "rayset/raysets/camera_field.h"
#include "rayset/raysets/camera_field_fit.h"
#include "rayset/render/tile_max_map.h"

namespace rayset::render {

// One reference view of a sampled camera field: the attribute function A of the rayset at one
// grid point (colour, and optionally disparity).
struct FieldView {
  PinholeCamera camera;
  int column = 0;
  int row = 0;
  // RGB, sRGB-encoded values in [0, 1].
  ImageF color;
  // Stereo disparity in pixels towards the camera one column over: d = f_x · b / z, b the
  // field's column baseline and z the depth along this camera's axis (docs/conventions.md,
  // as `rayset scene field` and `rayset mvs` write it). Non-finite: no value. Empty when the
  // field has no disparity maps.
  ImageF disparity;
  // Bounds of `disparity` that let disparity searching skip steps; empty without a map.
  TileMaxMap disparity_bound;
};

// A sampled camera field (chapter 6): the support surface and grid of the rayset, and one
// view per grid point, all of one image size.
class CameraField {
 public:
  // Fits the layout of `cameras` (raysets::FitCameraField) and attaches the images and, when
  // `disparities` is non-empty, one disparity map per camera. Throws InputError for mixed
  // image sizes, images that do not match their camera's size, cameras with lens distortion,
  // or cameras that form no field within `fit`.
  CameraField(const std::vector<PinholeCamera>& cameras, std::vector<ImageF> colors,
              std::vector<ImageF> disparities, const std::optional<FieldSurfaceSpec>& spec,
              const std::vector<std::optional<std::array<int, 2>>>& grid,
              const raysets::FieldFitOptions& fit = {});

  const raysets::SupportSurface& surface() const { return *layout_.surface; }
  const raysets::FieldLayout& layout() const { return layout_; }
  int columns() const { return layout_.columns; }
  int rows() const { return layout_.rows; }
  int width() const { return views_[0].color.width(); }
  int height() const { return views_[0].color.height(); }
  // Views in row-major grid order: view(col, row) = views()[row · columns + col].
  const std::vector<FieldView>& views() const { return views_; }
  const FieldView& view(int column, int row) const { return views_[row * columns() + column]; }
  // The rayset these views sample, with the first view's intrinsics.
  raysets::CameraFieldRayset Rayset() const;

  bool has_disparities() const { return !views_[0].disparity.empty(); }
  // Attaches one disparity map per view, in the order of views() (replacing any). Throws
  // InputError for a count or a map size that does not match the views.
  void SetDisparities(std::vector<ImageF> disparities);
  // The range of the finite values of all disparity maps; (0, 0) without maps.
  double min_disparity_px() const { return min_disparity_px_; }
  double max_disparity_px() const { return max_disparity_px_; }
  // The baseline b of the disparities: the distance between horizontally adjacent grid points.
  double baseline() const { return layout_.surface->ColumnBaseline(); }
  // The mean focal length f_x of the views, the f of d = f · b / z for the field as a whole.
  double focal_px() const { return focal_px_; }

 private:
  raysets::FieldLayout layout_;
  std::vector<FieldView> views_;
  double min_disparity_px_ = 0;
  double max_disparity_px_ = 0;
  double focal_px_ = 0;
};

// 8-bit images to values in [0, 1] and back (rounded, clamped); colours stay sRGB-encoded.
ImageF UnitFromU8(const ImageU8& image);
ImageU8 U8FromUnit(const ImageF& image);

// Reads a camera field's transforms.json (docs/formats.md), its images, and the disparity
// maps its frames name (all frames or none). Loads the views in parallel. Throws InputError
// naming the file for a missing or unreadable image or map, a map of the wrong size, and all
// the errors of CameraField's constructor.
CameraField LoadCameraField(const std::string& transforms_path,
                            const raysets::FieldFitOptions& fit = {});

// Writes `field` to `dir` (created): NNNN.png and, with maps, NNNN_disparity.pfm per view, and
// DIR/transforms.json with the `rayset` block (surface and grid cells). Returns the path of
// the transforms.json. Throws InputError when a file cannot be written.
std::string WriteCameraField(const CameraField& field, const std::string& dir);

}  // namespace rayset::render

#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rayset/core/camera.h"
#include "rayset/core/io/transforms.h"
#include "rayset/raysets/camera_field.h"

namespace rayset::raysets {

// How far real rigs may stray from the ideal camera field.
struct FieldFitOptions {
  // The largest distance of a camera centre from its grid point, as a fraction of the smaller
  // grid step.
  double position_tolerance = 0.1;
  // The largest angle between a camera's viewing direction and the surface normal at its grid
  // point, in degrees.
  double direction_tolerance_deg = 5.0;

  // Throws InputError unless both are positive and finite (the angle below 90°).
  void Check() const;
};

// The support surface and grid that a set of cameras forms.
struct FieldLayout {
  std::shared_ptr<const SupportSurface> surface;
  int columns = 0;
  int rows = 0;
  // Per input camera, its grid cell [col, row].
  std::vector<std::array<int, 2>> grid;
  // The largest deviations found, in the units of the tolerances.
  double max_position_deviation = 0;
  double max_direction_deviation_deg = 0;
  // What was given and what was inferred, one sentence each.
  std::vector<std::string> report;
};

// Fits the camera field that `cameras` sample (6.1). `spec` is the transforms.json's `rayset`
// block (nullopt: infer a plane when all cameras look the same way, else a cylinder whose axis
// all viewing directions are perpendicular to); `grid` holds each camera's given [col, row]
// (all or none). Throws InputError naming the camera and the bound when the cameras form no
// grid, do not lie on the surface or do not face its normal within `options`.
FieldLayout FitCameraField(const std::vector<PinholeCamera>& cameras,
                           const std::optional<FieldSurfaceSpec>& spec,
                           const std::vector<std::optional<std::array<int, 2>>>& grid,
                           const FieldFitOptions& options = {});

}  // namespace rayset::raysets

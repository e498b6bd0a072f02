#include "rayset/raysets/camera_field_fit.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "rayset/core/error.h"

namespace rayset::raysets {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kDegPerRad = 180 / std::numbers::pi;

double AngleDeg(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * kDegPerRad;
}

double WrapPi(double angle_rad) {
  return angle_rad - kTwoPi * std::floor((angle_rad + std::numbers::pi) / kTwoPi);
}

double Median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// Groups 1D values into clusters separated by gaps wider than `gap`, numbered in increasing
// order; returns the number of clusters.
int Cluster1D(const std::vector<double>& values, double gap, std::vector<int>* index) {
  std::vector<int> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });
  index->assign(values.size(), 0);
  int cluster = 0;
  for (std::size_t i = 1; i < order.size(); ++i) {
    if (values[order[i]] - values[order[i - 1]] > gap) ++cluster;
    (*index)[order[i]] = cluster;
  }
  return cluster + 1;
}

// Columns from x, rows from y: points of one column differ in x by much less than the distance
// between neighbouring cameras, so half the median nearest-neighbour distance separates them.
void InferGrid(const std::vector<Vec2>& xy, FieldLayout* layout) {
  std::vector<double> nearest(xy.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < xy.size(); ++i)
    for (std::size_t j = 0; j < xy.size(); ++j)
      if (i != j) nearest[i] = std::min(nearest[i], (xy[i] - xy[j]).norm());
  const double gap = 0.5 * Median(nearest);
  CheckInput(gap > 0, "camera field: two cameras share one centre");
  std::vector<double> x(xy.size()), y(xy.size());
  for (std::size_t i = 0; i < xy.size(); ++i)
    std::tie(x[i], y[i]) = std::pair(xy[i].x(), xy[i].y());
  std::vector<int> col, row;
  layout->columns = Cluster1D(x, gap, &col);
  layout->rows = Cluster1D(y, gap, &row);
  layout->grid.resize(xy.size());
  for (std::size_t i = 0; i < xy.size(); ++i) layout->grid[i] = {col[i], row[i]};
}

// Uses the given cells, shifted so that the smallest column and row are 0.
void GivenGrid(const std::vector<std::optional<std::array<int, 2>>>& grid, FieldLayout* layout) {
  int min_col = INT32_MAX, min_row = INT32_MAX, max_col = INT32_MIN, max_row = INT32_MIN;
  for (const auto& cell : grid) {
    min_col = std::min(min_col, (*cell)[0]);
    max_col = std::max(max_col, (*cell)[0]);
    min_row = std::min(min_row, (*cell)[1]);
    max_row = std::max(max_row, (*cell)[1]);
  }
  layout->columns = max_col - min_col + 1;
  layout->rows = max_row - min_row + 1;
  layout->grid.clear();
  for (const auto& cell : grid)
    layout->grid.push_back({(*cell)[0] - min_col, (*cell)[1] - min_row});
}

// Every cell of the grid holds exactly one camera.
void CheckGridComplete(const FieldLayout& layout) {
  const std::size_t n = layout.grid.size();
  std::vector<int> owner(std::size_t(layout.columns) * layout.rows, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const auto [c, r] = layout.grid[i];
    int& slot = owner[std::size_t(r) * layout.columns + c];
    CheckInput(slot < 0,
               "cameras form no grid: cameras {} and {} both fall in cell [{}, {}] of a {}x{} grid",
               slot, i, c, r, layout.columns, layout.rows);
    slot = int(i);
  }
  CheckInput(n == owner.size(),
             "cameras form no grid: {} cameras for a {}x{} grid ({} cells are empty)", n,
             layout.columns, layout.rows, owner.size() - n);
}

// Least-squares fit of value_i ≈ a + col_i · b (+ row_i · c) for each coordinate of `values`.
template <int D>
Eigen::Matrix<double, D, 3> FitAffine(const std::vector<Eigen::Matrix<double, D, 1>>& values,
                                      const FieldLayout& layout, bool use_col, bool use_row) {
  const int unknowns = 1 + int(use_col) + int(use_row);
  Eigen::MatrixXd design(values.size(), unknowns);
  Eigen::MatrixXd rhs(values.size(), D);
  for (std::size_t i = 0; i < values.size(); ++i) {
    int k = 0;
    design(i, k++) = 1;
    if (use_col) design(i, k++) = layout.grid[i][0];
    if (use_row) design(i, k++) = layout.grid[i][1];
    rhs.row(i) = values[i].transpose();
  }
  const Eigen::MatrixXd solution = design.colPivHouseholderQr().solve(rhs);
  Eigen::Matrix<double, D, 3> out = Eigen::Matrix<double, D, 3>::Zero();
  int k = 0;
  out.col(0) = solution.row(k++).transpose();
  if (use_col) out.col(1) = solution.row(k++).transpose();
  if (use_row) out.col(2) = solution.row(k++).transpose();
  return out;
}

Vec3 MeanAxis(const std::vector<PinholeCamera>& cameras, int axis) {
  Vec3 sum = Vec3::Zero();
  for (const PinholeCamera& camera : cameras) sum += camera.world_from_cam().linear().col(axis);
  return sum.normalized();
}

FieldLayout FitPlane(const std::vector<PinholeCamera>& cameras,
                     const std::vector<std::optional<std::array<int, 2>>>& grid, bool given_grid) {
  FieldLayout layout;
  const Vec3 forward = MeanAxis(cameras, 2);
  const Vec3 x_mean = MeanAxis(cameras, 0);
  const Vec3 right = (x_mean - x_mean.dot(forward) * forward).normalized();
  const Vec3 down = forward.cross(right);
  if (given_grid) {
    GivenGrid(grid, &layout);
  } else {
    std::vector<Vec2> xy;
    for (const PinholeCamera& camera : cameras)
      xy.emplace_back(camera.center().dot(right), camera.center().dot(down));
    InferGrid(xy, &layout);
  }
  CheckGridComplete(layout);
  std::vector<Vec3> centres;
  for (const PinholeCamera& camera : cameras) centres.push_back(camera.center());
  const Eigen::Matrix<double, 3, 3> fit =
      FitAffine<3>(centres, layout, layout.columns > 1, layout.rows > 1);
  Vec3 column_step = fit.col(1), row_step = fit.col(2);
  // A single row or column fixes one step; the other lies in the plane facing `forward`.
  if (layout.rows == 1) row_step = forward.cross(column_step);
  if (layout.columns == 1) column_step = row_step.cross(forward);
  Vec3 normal = column_step.cross(row_step).normalized();
  if (normal.dot(forward) < 0) normal = -normal;
  Mat3 rotation;
  rotation.col(0) = (right - right.dot(normal) * normal).normalized();
  rotation.col(2) = normal;
  rotation.col(1) = normal.cross(rotation.col(0));
  layout.surface = std::make_shared<PlanarSurface>(fit.col(0), column_step, row_step, rotation);
  return layout;
}

// The axis, radius and facing of a cylindrical field from `spec`, or else inferred: the viewing
// directions of a cylindrical field are all perpendicular to its axis, and their lines pass
// through it.
CylindricalSurface::Params CylinderOfViews(const std::vector<PinholeCamera>& cameras,
                                           const std::optional<FieldSurfaceSpec>& spec) {
  CylindricalSurface::Params p;
  if (spec) {
    p.axis_point = spec->axis_point;
    p.axis = spec->axis_direction.normalized();
    p.radius = spec->radius;
    p.inward = spec->facing_inward;
    return p;
  }
  Mat3 scatter = Mat3::Zero();
  for (const PinholeCamera& camera : cameras)
    scatter += camera.forward() * camera.forward().transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> eigen(scatter);
  p.axis = eigen.eigenvectors().col(0);
  Mat3 normal_matrix = Mat3::Zero();
  Vec3 rhs = Vec3::Zero();
  for (const PinholeCamera& camera : cameras) {
    const Mat3 off_line = Mat3::Identity() - camera.forward() * camera.forward().transpose();
    normal_matrix += off_line;
    rhs += off_line * camera.center();
  }
  p.axis_point = normal_matrix.colPivHouseholderQr().solve(rhs);
  double facing = 0, radius = 0;
  for (const PinholeCamera& camera : cameras) {
    const Vec3 offset = camera.center() - p.axis_point;
    facing -= camera.forward().dot(offset);
    radius += (offset - offset.dot(p.axis) * p.axis).norm();
  }
  p.inward = facing > 0;
  p.radius = radius / double(cameras.size());
  CheckInput(std::isfinite(p.radius) && p.radius > 0,
             "camera field: the cameras' viewing directions meet in no cylinder axis");
  return p;
}

// The grid of cameras at angles `theta_rad` and heights `height` on the cylinder `p`: the angles
// unwrapped after their widest gap, columns increasing along the image x axis.
void InferCylinderGrid(const std::vector<PinholeCamera>& cameras,
                       const CylindricalSurface::Params& p, const std::vector<double>& theta_rad,
                       const std::vector<double>& height, FieldLayout* layout) {
  const Vec3 binormal = p.axis.cross(p.reference);
  std::vector<double> sorted = theta_rad;
  std::sort(sorted.begin(), sorted.end());
  double widest = kTwoPi + sorted.front() - sorted.back(), start = sorted.front();
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i] - sorted[i - 1] > widest) widest = sorted[i] - sorted[i - 1], start = sorted[i];
  double along_x = 0;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const Vec3 tangent =
        p.axis.cross(std::cos(theta_rad[i]) * p.reference + std::sin(theta_rad[i]) * binormal);
    along_x += tangent.dot(cameras[i].world_from_cam().linear().col(0));
  }
  const double sign = along_x >= 0 ? 1 : -1;
  std::vector<Vec2> xy;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const double unwrapped =
        theta_rad[i] - start - kTwoPi * std::floor((theta_rad[i] - start) / kTwoPi);
    xy.emplace_back(sign * p.radius * unwrapped, p.down_sign * height[i]);
  }
  InferGrid(xy, layout);
}

// θ0, Δθ, h0 and Δh of the cylinder `p` by least squares over the cameras' angles `theta_rad`
// and heights `height` in the grid of `layout`: Δθ first from horizontally adjacent cameras,
// then every angle unwrapped against it.
void FitCylinderSteps(const FieldLayout& layout, const std::vector<double>& theta_rad,
                      const std::vector<double>& height, const FieldFitOptions& options,
                      CylindricalSurface::Params* p) {
  const std::size_t n = theta_rad.size();
  std::vector<int> at(std::size_t(layout.columns) * layout.rows);
  for (std::size_t i = 0; i < n; ++i)
    at[std::size_t(layout.grid[i][1]) * layout.columns + layout.grid[i][0]] = int(i);
  std::vector<double> steps;
  for (int r = 0; r < layout.rows; ++r)
    for (int c = 0; c + 1 < layout.columns; ++c)
      steps.push_back(WrapPi(theta_rad[at[r * layout.columns + c + 1]] -
                             theta_rad[at[r * layout.columns + c]]));
  const double dtheta = Median(steps);
  CheckInput(std::abs(dtheta) > 1e-9, "camera field: adjacent columns share one angle");
  std::vector<Eigen::Matrix<double, 2, 1>> angle_height;
  for (std::size_t i = 0; i < n; ++i) {
    const double predicted = theta_rad[0] + (layout.grid[i][0] - layout.grid[0][0]) * dtheta;
    angle_height.emplace_back(predicted + WrapPi(theta_rad[i] - predicted), height[i]);
  }
  const Eigen::Matrix<double, 2, 3> fit = FitAffine<2>(angle_height, layout, true, layout.rows > 1);
  p->theta0_rad = fit(0, 0);
  p->dtheta_rad = fit(0, 1);
  p->h0 = fit(1, 0);
  p->dh = layout.rows > 1 ? fit(1, 2)
                          : p->down_sign * 2 * p->radius * std::sin(0.5 * std::abs(p->dtheta_rad));
  p->columns = layout.columns;
  // A full turn within the tolerance is made exact, so that the last column meets the first.
  if (std::abs(layout.columns * std::abs(p->dtheta_rad) - kTwoPi) <
      options.position_tolerance * std::abs(p->dtheta_rad)) {
    p->dtheta_rad = std::copysign(kTwoPi / layout.columns, p->dtheta_rad);
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i)
      sum += angle_height[i](0) - layout.grid[i][0] * p->dtheta_rad;
    p->theta0_rad = sum / double(n);
  }
}

FieldLayout FitCylinder(const std::vector<PinholeCamera>& cameras,
                        const std::optional<FieldSurfaceSpec>& spec,
                        const std::vector<std::optional<std::array<int, 2>>>& grid, bool given_grid,
                        const FieldFitOptions& options) {
  CylindricalSurface::Params p = CylinderOfViews(cameras, spec);
  p.down_sign = MeanAxis(cameras, 1).dot(p.axis) >= 0 ? 1 : -1;
  const Vec3 first = cameras[0].center() - p.axis_point;
  p.reference = (first - first.dot(p.axis) * p.axis).normalized();
  const Vec3 binormal = p.axis.cross(p.reference);
  std::vector<double> theta, height;
  for (const PinholeCamera& camera : cameras) {
    const Vec3 offset = camera.center() - p.axis_point;
    theta.push_back(std::atan2(offset.dot(binormal), offset.dot(p.reference)));
    height.push_back(offset.dot(p.axis));
  }
  FieldLayout layout;
  if (given_grid) {
    GivenGrid(grid, &layout);
  } else {
    InferCylinderGrid(cameras, p, theta, height, &layout);
  }
  CheckGridComplete(layout);
  CheckInput(layout.columns >= 2, "camera field: a cylindrical field needs at least 2 columns");
  FitCylinderSteps(layout, theta, height, options, &p);
  layout.surface = std::make_shared<CylindricalSurface>(p);
  return layout;
}

// Records the largest deviations of the cameras from the layout's ideal cameras; throws
// InputError naming the first camera beyond the tolerances.
void CheckDeviations(const std::vector<PinholeCamera>& cameras, const FieldFitOptions& options,
                     FieldLayout* layout) {
  const SupportSurface& surface = *layout->surface;
  double step = surface.ColumnBaseline();
  if (layout->rows > 1) step = std::min(step, (surface.Point(0, 1) - surface.Point(0, 0)).norm());
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const auto [c, r] = layout->grid[i];
    const double position = (cameras[i].center() - surface.Point(c, r)).norm() / step;
    CheckInput(position <= options.position_tolerance,
               "cameras form no {} camera field: camera {} (cell [{}, {}]) is {:.3g} grid steps "
               "from its grid point (tolerance {})",
               surface.kind(), i, c, r, position, options.position_tolerance);
    const double angle = AngleDeg(cameras[i].forward(), surface.CameraRotation(c, r).col(2));
    CheckInput(angle <= options.direction_tolerance_deg,
               "cameras form no {} camera field: camera {} (cell [{}, {}]) looks {:.3g}° away from "
               "the surface normal (tolerance {}°)",
               surface.kind(), i, c, r, angle, options.direction_tolerance_deg);
    layout->max_position_deviation = std::max(layout->max_position_deviation, position);
    layout->max_direction_deviation_deg = std::max(layout->max_direction_deviation_deg, angle);
  }
}

}  // namespace

void FieldFitOptions::Check() const {
  CheckInput(std::isfinite(position_tolerance) && position_tolerance > 0,
             "camera field position tolerance {} must be positive", position_tolerance);
  CheckInput(std::isfinite(direction_tolerance_deg) && direction_tolerance_deg > 0 &&
                 direction_tolerance_deg < 90,
             "camera field direction tolerance {}° must lie in (0, 90)", direction_tolerance_deg);
}

FieldLayout FitCameraField(const std::vector<PinholeCamera>& cameras,
                           const std::optional<FieldSurfaceSpec>& spec,
                           const std::vector<std::optional<std::array<int, 2>>>& grid,
                           const FieldFitOptions& options) {
  options.Check();
  CheckInput(cameras.size() >= 2, "a camera field needs at least 2 cameras, not {}",
             cameras.size());
  CheckInput(grid.size() == cameras.size(), "camera field: {} grid cells for {} cameras",
             grid.size(), cameras.size());
  const std::size_t given =
      std::count_if(grid.begin(), grid.end(), [](const auto& g) { return g.has_value(); });
  CheckInput(given == 0 || given == grid.size(),
             "camera field: {} of {} frames give a 'grid' cell; give all or none", given,
             grid.size());
  const bool given_grid = given > 0;

  FieldLayout layout;
  std::string surface_source;
  if (spec) {
    surface_source = "given";
    layout = spec->kind == FieldSurfaceSpec::Kind::kPlane
                 ? FitPlane(cameras, grid, given_grid)
                 : FitCylinder(cameras, spec, grid, given_grid, options);
  } else {
    const Vec3 forward = MeanAxis(cameras, 2);
    double spread = 0;
    for (const PinholeCamera& camera : cameras)
      spread = std::max(spread, AngleDeg(camera.forward(), forward));
    if (spread <= options.direction_tolerance_deg) {
      surface_source =
          fmt::format("inferred: all cameras look within {:.2g}° of one direction", spread);
      layout = FitPlane(cameras, grid, given_grid);
    } else {
      surface_source = fmt::format(
          "inferred: viewing directions spread over {:.3g}°, all perpendicular to one axis",
          spread);
      layout = FitCylinder(cameras, std::nullopt, grid, given_grid, options);
    }
  }
  CheckDeviations(cameras, options, &layout);
  layout.report.push_back(
      fmt::format("surface ({}): {}", surface_source, layout.surface->Describe()));
  layout.report.push_back(fmt::format("grid ({}): {} columns x {} rows",
                                      given_grid ? "given" : "inferred from the camera centres",
                                      layout.columns, layout.rows));
  layout.report.push_back(fmt::format(
      "largest deviation from the ideal field: {:.3g} grid steps, {:.3g}° (tolerances {}, {}°)",
      layout.max_position_deviation, layout.max_direction_deviation_deg, options.position_tolerance,
      options.direction_tolerance_deg));
  return layout;
}

}  // namespace rayset::raysets

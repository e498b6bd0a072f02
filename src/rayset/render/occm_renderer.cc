#include "rayset/render/occm_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include <fmt/format.h>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"

namespace rayset::render {

// The intermediate camera of Section 4.1.3 for one view, in the cylinder's frame: centre C, a
// horizontal optical axis `forward` towards the cylinder's axis, image y down the axis, focal
// length `focal_px`; its image covers the virtual pixel coordinates [x0, x0 + width) ×
// [y0, y0 + height) (0 on the optical axis).
struct IntermediateGeometry {
  Vec3 center = Vec3::Zero();
  Vec3 forward = Vec3::UnitX();
  Vec3 right = Vec3::UnitY();
  double focal_px = 1;
  double x0 = 0;
  double y0 = 0;
  int width = 0;
  int height = 0;
  // Rotation from the output camera's frame to the intermediate camera's frame.
  Mat3 intermediate_from_camera = Mat3::Identity();
};

namespace {

constexpr double kPi = std::numbers::pi;

std::uint32_t PackRgba(const std::uint8_t* rgb, std::uint8_t alpha) {
  return std::uint32_t(rgb[0]) | (std::uint32_t(rgb[1]) << 8) | (std::uint32_t(rgb[2]) << 16) |
         (std::uint32_t(alpha) << 24);
}

// The bounding box [min, max) of a set of intermediate image points, in virtual pixels.
struct Box2 {
  double x_min = INFINITY, y_min = INFINITY, x_max = -INFINITY, y_max = -INFINITY;
  void Add(double x, double y) {
    x_min = std::min(x_min, x);
    x_max = std::max(x_max, x);
    y_min = std::min(y_min, y);
    y_max = std::max(y_max, y);
  }
  Box2 Intersect(const Box2& other) const {
    return {std::max(x_min, other.x_min), std::max(y_min, other.y_min),
            std::min(x_max, other.x_max), std::min(y_max, other.y_max)};
  }
  bool empty() const { return !(x_min < x_max && y_min < y_max); }
};

// The intermediate camera of `camera` (Section 4.1.3): same centre, optical axis horizontal
// towards the cylinder's axis, its image the part of the plane where both the cylinder and the
// view can appear (empty when they cannot meet), within options.max_intermediate_size.
IntermediateGeometry IntermediateCamera(const raysets::OccmCylinder& cylinder,
                                        const PinholeCamera& camera,
                                        const OccmRenderOptions& options) {
  const Intrinsics& k = camera.intrinsics();
  // Every ray that can meet the cylinder from outside has a positive depth along it.
  IntermediateGeometry g;
  const Isometry3 cylinder_from_world = cylinder.world_from_cylinder.inverse();
  g.center = cylinder_from_world * camera.center();
  const double distance = std::hypot(g.center.x(), g.center.y());
  g.forward = Vec3(-g.center.x(), -g.center.y(), 0) / distance;
  g.right = Vec3(g.forward.y(), -g.forward.x(), 0);
  Mat3 cylinder_from_intermediate;
  cylinder_from_intermediate.col(0) = g.right;
  cylinder_from_intermediate.col(1) = -Vec3::UnitZ();
  cylinder_from_intermediate.col(2) = g.forward;
  g.intermediate_from_camera = cylinder_from_intermediate.transpose() *
                               cylinder_from_world.linear() * camera.world_from_cam().linear();
  const double radius = cylinder.radius_m, half_height = cylinder.height_m / 2;
  g.focal_px = options.intermediate_scale * std::max(k.fx, k.fy);

  for (int attempt = 0; attempt < 2; ++attempt) {
    // Where the cylinder can appear: within ±asin(R / distance) of the axis, and between the
    // projections of its top and bottom rims at the nearest depth, distance − R.
    Box2 cylinder_box;
    const double half_width =
        g.focal_px * radius / std::sqrt(distance * distance - radius * radius);
    const double nearest = distance - radius;
    cylinder_box.Add(-half_width, g.focal_px * (g.center.z() - half_height) / nearest);
    cylinder_box.Add(half_width, g.focal_px * (g.center.z() + half_height) / nearest);
    // Where the output view looks: the image of its corners (a projective map takes the image
    // rectangle to a quadrilateral when every corner lies in front; otherwise the region is
    // unbounded and the cylinder's box alone bounds it). Distortion bends the edges, so it uses
    // the cylinder's box too.
    Box2 view_box = cylinder_box;
    if (!k.has_distortion()) {
      Box2 corners;
      bool all_in_front = true;
      for (const auto& [x, y] :
           {std::pair{0.0, 0.0}, std::pair{double(k.width), 0.0}, std::pair{0.0, double(k.height)},
            std::pair{double(k.width), double(k.height)}}) {
        const Vec3 ray =
            g.intermediate_from_camera * Vec3((x - k.cx) / k.fx, (y - k.cy) / k.fy, 1.0);
        if (ray.z() <= 1e-9 * ray.norm()) {
          all_in_front = false;
          break;
        }
        corners.Add(g.focal_px * ray.x() / ray.z(), g.focal_px * ray.y() / ray.z());
      }
      if (all_in_front) view_box = corners;
    }
    const Box2 box = cylinder_box.Intersect(view_box);
    if (box.empty()) {
      g.width = g.height = 0;
      break;
    }
    g.x0 = std::floor(box.x_min) - 1;
    g.y0 = std::floor(box.y_min) - 1;
    const double width = std::ceil(box.x_max) + 1 - g.x0, height = std::ceil(box.y_max) + 1 - g.y0;
    const double limit = options.max_intermediate_size;
    if (width <= limit && height <= limit) {
      g.width = int(width);
      g.height = int(height);
      break;
    }
    // Too large (a wide-angle view close to the cylinder): lower the intermediate resolution.
    g.focal_px *= 0.999 * limit / std::max(width, height);
    g.width = g.height = 0;
  }

  return g;
}

}  // namespace

void OccmRenderOptions::Check() const {
  CheckInput(std::isfinite(max_depth_slope) && max_depth_slope >= 0,
             "OCCM max_depth_slope {} is negative", max_depth_slope);
  CheckInput(std::isfinite(max_riser_slope) && max_riser_slope >= max_depth_slope,
             "OCCM max_riser_slope {} is below max_depth_slope {}", max_riser_slope,
             max_depth_slope);
  CheckInput(std::isfinite(intermediate_scale) && intermediate_scale > 0,
             "OCCM intermediate_scale {} is not positive", intermediate_scale);
  CheckInput(max_intermediate_size >= 16, "OCCM max_intermediate_size {} is below 16",
             max_intermediate_size);
}

std::string OccmViewpointProblem(const raysets::OccmCylinder& cylinder, const Vec3& center_world) {
  const Vec3 local = cylinder.world_from_cylinder.inverse() * center_world;
  const double distance = std::hypot(local.x(), local.y());
  if (!center_world.allFinite()) return "the viewpoint is not finite";
  if (distance <= cylinder.radius_m) {
    return fmt::format(
        "viewpoint ({:.4g}, {:.4g}, {:.4g}) is inside the bounding cylinder: {:.4g} m from its "
        "axis, not beyond its radius {:.4g} m",
        center_world.x(), center_world.y(), center_world.z(), distance, cylinder.radius_m);
  }
  if (std::abs(local.z()) > cylinder.height_m / 2) {
    return fmt::format(
        "viewpoint ({:.4g}, {:.4g}, {:.4g}) is beyond the cylinder's height range: {:.4g} m from "
        "its mid-height, outside ±{:.4g} m",
        center_world.x(), center_world.y(), center_world.z(), local.z(), cylinder.height_m / 2);
  }
  return "";
}

OccmRenderer::OccmRenderer(const raysets::Occm& occm, const OccmRenderOptions& options)
    : occm_(occm), options_(options) {
  options_.Check();
  const raysets::OccmRayset& rayset = occm.rayset();
  const raysets::OccmSize& size = rayset.size();
  const double levels = double((1 << occm.depth_bits()) - 1);
  for (int i = 0; i < size.mosaics; ++i) {
    radius_m_.push_back(rayset.Radius(i));
    depth_step_m_.push_back(rayset.ChordLength(rayset.Radius(i)) / (levels - 1));
  }
  for (int k = 0; k < size.rows; ++k) height_m_.push_back(rayset.Height(k));
}

OccmView OccmRenderer::Render(const PinholeCamera& camera) {
  OccmView view;
  Render(camera, &view);
  return view;
}

void OccmRenderer::Render(const PinholeCamera& camera, OccmView* view) {
  const raysets::OccmCylinder& cylinder = occm_.rayset().cylinder();
  const std::string problem = OccmViewpointProblem(cylinder, camera.center());
  CheckInput(problem.empty(), "{}", problem);
  const Intrinsics& k = camera.intrinsics();
  if (view->color.width() != k.width || view->color.height() != k.height ||
      view->color.channels() != 3) {
    view->color = ImageU8(k.width, k.height, 3);
  }
  if (view->mask.width() != k.width || view->mask.height() != k.height) {
    view->mask = ImageU8(k.width, k.height, 1);
  }

  const IntermediateGeometry g = IntermediateCamera(cylinder, camera, options_);
  intermediate_width_ = g.width;
  intermediate_height_ = g.height;
  intermediate_.resize(std::size_t(g.width) * g.height);
  if (g.width > 0) {
    if (occm_.depth_bits() == 8) {
      WarpColumns(g, occm_.depth8_bytes().data());
    } else {
      WarpColumns(g, occm_.depth16_values().data());
    }
  }
  PostWarp(camera, g, view);
}

namespace {

// Step 1's bilinear blend of the four warped stored columns (`warped`, `height` texels each)
// into `column`: colours weighted by weight and coverage, the coverage summed.
void BlendColumns(const std::uint32_t* warped, const float weights[4], int height,
                  std::uint32_t background, std::uint32_t* column) {
  for (int y = 0; y < height; ++y) {
    float sum[3] = {0, 0, 0}, coverage = 0;
    for (int n = 0; n < 4; ++n) {
      const std::uint32_t texel = warped[std::size_t(n) * height + y];
      if ((texel >> 24) == 0) continue;
      const float weight = weights[n] * float(texel >> 24) * (1 / 255.f);
      coverage += weight;
      sum[0] += weight * float(texel & 0xff);
      sum[1] += weight * float((texel >> 8) & 0xff);
      sum[2] += weight * float((texel >> 16) & 0xff);
    }
    if (coverage <= 0) {
      column[y] = background;
      continue;
    }
    const float scale = 1 / coverage;
    const std::uint8_t rgb[3] = {std::uint8_t(sum[0] * scale + 0.5f),
                                 std::uint8_t(sum[1] * scale + 0.5f),
                                 std::uint8_t(sum[2] * scale + 0.5f)};
    column[y] = PackRgba(rgb, std::uint8_t(std::lround(255 * std::min(coverage, 1.f))));
  }
}

// An edge of a sample's span in an intermediate column: its row coordinate and the colour and
// coverage there.
struct SpanEdge {
  double y;
  float value[4];
};

// One sample as it is splatted: its own colour and coverage, the row its centre projects to
// and its intermediate depth.
struct SplatSample {
  float value[4];
  double centre;
  float z;
};

// Steps 1 and 2 of the renderer for one view: each intermediate column from the four stored
// columns around its plane of rays, each warped forward into the column.
template <typename DepthCode>
class ColumnWarp {
 public:
  ColumnWarp(const raysets::Occm& occm, const OccmRenderOptions& options,
             const IntermediateGeometry& g, const DepthCode* depth_codes,
             const std::vector<double>& radius_m, const std::vector<double>& height_m,
             const std::vector<double>& depth_step_m)
      : rayset_(occm.rayset()),
        g_(g),
        depth_codes_(depth_codes),
        colors_(occm.color_bytes().data()),
        coverages_(occm.coverage_bytes().data()),
        radius_m_(radius_m.data()),
        heights_(height_m.data()),
        depth_step_m_(depth_step_m.data()),
        mosaics_(rayset_.size().mosaics),
        angles_(rayset_.size().angles),
        rows_(rayset_.size().rows),
        radius_(rayset_.cylinder().radius_m),
        radius_step_(rayset_.radius_step_m()),
        angle_step_(rayset_.angle_step_rad()),
        row_step_(rayset_.row_step_m()),
        levels_(double((1 << occm.depth_bits()) - 1)),
        max_step_(options.max_depth_slope * row_step_),
        max_riser_(options.max_riser_slope * row_step_),
        background_(PackRgba(options.background.data(), 0)) {
    // The continuous row index of the viewer's height: rows above it are warped top down, rows
    // below it bottom up, each half towards the viewer's height (occlusion-compatible order).
    const double eye_row = (rayset_.cylinder().height_m / 2 - g.center.z()) / row_step_ - 0.5;
    last_upper_ = std::clamp(int(std::floor(eye_row)), -1, rows_ - 1);
  }

  // Intermediate column c (g.height texels).
  void RenderColumn(std::int64_t c, std::uint32_t* column) const;

 private:
  // The stored column (i, j) as the forward warp reads it: its samples, and each sample's
  // intermediate depth and its inverse (computed once: the edges share them).
  struct StoredColumn {
    const DepthCode* codes;
    const std::uint8_t* rgb;
    const std::uint8_t* cover;
    double depth_step;
    const double* depths;
    const double* inverses;
    // The depth along the stored ray of sample k.
    double DepthOf(double levels, int k) const { return (levels - double(codes[k])) * depth_step; }
  };

  // Intermediate row coordinate of the point at height z and intermediate depth 1 / inverse.
  double Project(double z, double inverse) const {
    return g_.focal_px * (g_.center.z() - z) * inverse - g_.y0;
  }
  StoredColumn Prepare(int i, int j) const;
  void WarpStoredColumn(int i, int j, bool depth_test, std::uint32_t* column, float* depth) const;
  void Splat(const StoredColumn& stored, int k, bool depth_test, std::uint32_t* column,
             float* depth) const;
  SpanEdge Edge(const StoredColumn& stored, int k, int n, const float own_value[4], double own_z,
                double open_z) const;
  void Ramp(const SplatSample& sample, int y_begin, int y_end, const SpanEdge& to, bool depth_test,
            std::uint32_t* column, float* depth) const;

  const raysets::OccmRayset& rayset_;
  const IntermediateGeometry& g_;
  const DepthCode* depth_codes_;
  const std::uint8_t* colors_;
  const std::uint8_t* coverages_;
  const double* radius_m_;
  const double* heights_;
  const double* depth_step_m_;
  int mosaics_, angles_, rows_;
  double radius_, radius_step_, angle_step_, row_step_;
  double levels_;
  double max_step_, max_riser_;
  std::uint32_t background_;
  int last_upper_ = -1;
};

template <typename DepthCode>
typename ColumnWarp<DepthCode>::StoredColumn ColumnWarp<DepthCode>::Prepare(int i, int j) const {
  // The stored ray (Eq. 4-1): a point at depth t along it has intermediate depth a + b · t.
  const double r_i = radius_m_[i], alpha_j = rayset_.Angle(j);
  const double start_angle = alpha_j + std::acos(std::clamp(r_i / radius_, -1.0, 1.0));
  const Vec3 start(radius_ * std::cos(start_angle), radius_ * std::sin(start_angle), 0);
  const Vec3 direction(std::sin(alpha_j), -std::cos(alpha_j), 0);
  const double a = (start - Vec3(g_.center.x(), g_.center.y(), 0)).dot(g_.forward);
  const double b = direction.dot(g_.forward);
  const std::int64_t offset = (std::int64_t(j) * mosaics_ + i) * rows_;
  StoredColumn stored{depth_codes_ + offset,
                      colors_ + offset * 3,
                      coverages_ + offset,
                      depth_step_m_[i],
                      nullptr,
                      nullptr};
  thread_local std::vector<double> depths, inverses;
  depths.resize(rows_);
  inverses.resize(rows_);
  for (int k = 0; k < rows_; ++k) {
    if (stored.codes[k] == 0) continue;
    depths[k] = a + b * stored.DepthOf(levels_, k);
    inverses[k] = 1 / depths[k];
  }
  stored.depths = depths.data();
  stored.inverses = inverses.data();
  return stored;
}

// Step 2, forward 1D warping of the stored column (i, j) into `column` (colour, alpha 255 where
// covered) and `depth` (intermediate depth): each sample, placed in 3D by its depth along the
// stored ray, covers the rows between its edges. What hides a point lies between it and the
// viewer, so at heights between theirs: drawing from the column's ends towards the viewer's
// height is occlusion-compatible. With `depth_test` a sample is drawn only where it is nearer
// than what the column holds (the reverse column, drawn behind the near side).
template <typename DepthCode>
void ColumnWarp<DepthCode>::WarpStoredColumn(int i, int j, bool depth_test, std::uint32_t* column,
                                             float* depth) const {
  const StoredColumn stored = Prepare(i, j);
  for (int k = 0; k <= last_upper_; ++k) Splat(stored, k, depth_test, column, depth);
  for (int k = rows_ - 1; k > last_upper_; --k) Splat(stored, k, depth_test, column, depth);
}

// The edge shared with neighbour n (k ± 1), and the colour and coverage there: the 3D midpoint
// and the mean of both samples when they are one surface, or when their separate edges would
// leave a gap (a step whose riser faces the viewer, the grazing surface the horizontal rays
// sample sparsely); the sample's own half row (at height `own_z`) at an occlusion edge; and where
// n is empty (a silhouette), n's centre (at `open_z`), at which the coverage reaches n's 0: the
// coverage is interpolated linearly between sample centres, so that its ½ level, the mask's edge,
// lies where the cells' coverages put the silhouette.
template <typename DepthCode>
SpanEdge ColumnWarp<DepthCode>::Edge(const StoredColumn& stored, int k, int n,
                                     const float own_value[4], double own_z, double open_z) const {
  const double inverse = stored.inverses[k];
  SpanEdge result{Project(own_z, inverse),
                  {own_value[0], own_value[1], own_value[2], own_value[3]}};
  if (n < 0 || n >= rows_ || stored.codes[n] == 0) {
    result.y = Project(open_z, inverse);
    result.value[3] = 0;
    return result;
  }
  const double t = stored.DepthOf(levels_, k), tn = stored.DepthOf(levels_, n);
  const bool one_surface = std::abs(tn - t) <= max_step_;
  if (!one_surface) {
    if (std::abs(tn - t) > max_riser_) return result;
    const double other = Project(own_z, stored.inverses[n]);
    if (n < k ? other >= result.y : other <= result.y) return result;
  }
  result.y = Project((heights_[k] + heights_[n]) / 2, 2 / (stored.depths[k] + stored.depths[n]));
  const std::uint8_t* next = stored.rgb + 3 * n;
  for (int ch = 0; ch < 3; ++ch) result.value[ch] = 0.5f * (own_value[ch] + float(next[ch]));
  result.value[3] = 0.5f * (own_value[3] + float(stored.cover[n]));
  return result;
}

template <typename DepthCode>
void ColumnWarp<DepthCode>::Splat(const StoredColumn& stored, int k, bool depth_test,
                                  std::uint32_t* column, float* depth) const {
  if (stored.codes[k] == 0) return;
  const std::uint8_t* own = stored.rgb + 3 * k;
  SplatSample sample{{float(own[0]), float(own[1]), float(own[2]), float(stored.cover[k])},
                     Project(heights_[k], stored.inverses[k]),
                     float(stored.depths[k])};
  const SpanEdge top =
      Edge(stored, k, k - 1, sample.value, heights_[k] + row_step_ / 2, heights_[k] + row_step_);
  const SpanEdge bottom =
      Edge(stored, k, k + 1, sample.value, heights_[k] - row_step_ / 2, heights_[k] - row_step_);
  const int first = std::max(0, int(std::ceil(top.y - 0.5)));
  const int end = std::min(g_.height, int(std::ceil(bottom.y - 0.5)));
  if (first >= end) return;
  const int middle = std::clamp(int(std::ceil(sample.centre - 0.5)), first, end);
  Ramp(sample, first, middle, top, depth_test, column, depth);
  Ramp(sample, middle, end, bottom, depth_test, column, depth);
}

// One half of a sample's span, rows [y_begin, y_end): a linear ramp in y of colour and coverage
// from the edge's to the sample's own at its projection, so that a magnified surface is
// interpolated, not stepped.
template <typename DepthCode>
void ColumnWarp<DepthCode>::Ramp(const SplatSample& sample, int y_begin, int y_end,
                                 const SpanEdge& to, bool depth_test, std::uint32_t* column,
                                 float* depth) const {
  if (y_begin >= y_end) return;
  const float* own_value = sample.value;
  const float z = sample.z;
  const float span = float(std::max(std::abs(sample.centre - to.y), 1e-6));
  const float distance = std::abs(float(y_begin + 0.5 - sample.centre));
  const float sign = y_begin + 0.5 < sample.centre ? -1.f : 1.f;
  float value[4], step[4];
  for (int ch = 0; ch < 4; ++ch) {
    const float delta = (to.value[ch] - own_value[ch]) / span;
    step[ch] = sign * delta;
    value[ch] = own_value[ch] + 0.5f + delta * distance;
  }
  // Of two samples on one pixel the larger coverage is kept: both sides of one line share one
  // coverage, so their union is not larger. The colour is the front one's (the later, as the
  // order is occlusion-compatible, or with the depth test the nearer), laid "over" the earlier
  // one's within the column (a nearer edge before a farther surface); blending the reverse
  // column's colour in behind measured worse at the silhouettes.
  if (own_value[3] == 255 && to.value[3] == 255) {
    // A fully covered span, as most are: the colour alone.
    for (int y = y_begin; y < y_end; ++y) {
      if (!depth_test || depth[y] > z) {
        column[y] = std::uint32_t(value[0]) | (std::uint32_t(value[1]) << 8) |
                    (std::uint32_t(value[2]) << 16) | 0xff000000u;
        depth[y] = z;
      } else {
        column[y] |= 0xff000000u;
      }
      for (int ch = 0; ch < 3; ++ch) value[ch] += step[ch];
    }
    return;
  }
  for (int y = y_begin; y < y_end; ++y) {
    const std::uint32_t alpha = std::uint32_t(value[3]);
    const std::uint32_t held = column[y] >> 24;
    if (alpha != 0 && !depth_test && held != 0) {
      const float front = float(alpha) * (1 / 255.f);
      const float back = (1 - front) * float(held) * (1 / 255.f);
      const std::uint32_t behind = column[y];
      std::uint32_t over = std::max(alpha, held) << 24;
      for (int ch = 0; ch < 3; ++ch) {
        // value[] carries the rounding's ½.
        const float c = front * (value[ch] - 0.5f) + back * float((behind >> (8 * ch)) & 0xff);
        over |= std::uint32_t(c / (front + back) + 0.5f) << (8 * ch);
      }
      column[y] = over;
      depth[y] = z;
    } else if (alpha != 0 && (!depth_test || depth[y] > z)) {
      column[y] = std::uint32_t(value[0]) | (std::uint32_t(value[1]) << 8) |
                  (std::uint32_t(value[2]) << 16) | (std::max(alpha, held) << 24);
      depth[y] = z;
    } else if (alpha > held) {
      column[y] = (column[y] & 0xffffffu) | (alpha << 24);
    }
    for (int ch = 0; ch < 4; ++ch) value[ch] += step[ch];
  }
}

template <typename DepthCode>
void ColumnWarp<DepthCode>::RenderColumn(std::int64_t c, std::uint32_t* column) const {
  const int height = g_.height;
  // Step 1, backward mapping: the column's horizontal direction d' and its (r, α) by Eq. 4-3
  // (O' = 0: r is the signed distance of the line from the axis).
  const double slope = (g_.x0 + double(c) + 0.5) / g_.focal_px;
  const Vec3 d = (g_.forward + slope * g_.right).normalized();
  const double r = d.x() * g_.center.y() - d.y() * g_.center.x();
  if (std::abs(r) >= radius_) {
    std::fill(column, column + height, background_);
    return;
  }
  const double alpha = std::atan2(d.y(), d.x()) + kPi / 2;
  // The four stored columns around (r, α), blended bilinearly after warping each, so that
  // colours and silhouettes move smoothly between mosaics and angles.
  const double fi = std::clamp((r + radius_) / radius_step_ - 0.5, 0.0, double(mosaics_ - 1));
  const int i0 = std::min(int(fi), std::max(mosaics_ - 2, 0));
  const double wi = mosaics_ > 1 ? fi - i0 : 0;
  const double fj = alpha / angle_step_;
  const double j_floor = std::floor(fj);
  const double wj = fj - j_floor;
  const int j0 = int(((std::int64_t(j_floor) % angles_) + angles_) % angles_);
  const int j1 = (j0 + 1) % angles_;
  thread_local std::vector<std::uint32_t> scratch;
  thread_local std::vector<float> scratch_depth;
  scratch.resize(std::size_t(4) * height);
  scratch_depth.resize(std::size_t(4) * height);
  const int is[4] = {i0, std::min(i0 + 1, mosaics_ - 1), i0, std::min(i0 + 1, mosaics_ - 1)};
  const int js[4] = {j0, j0, j1, j1};
  const float weights[4] = {float((1 - wi) * (1 - wj)), float(wi * (1 - wj)), float((1 - wi) * wj),
                            float(wi * wj)};
  for (int n = 0; n < 4; ++n) {
    std::uint32_t* warped = scratch.data() + std::size_t(n) * height;
    float* depth = scratch_depth.data() + std::size_t(n) * height;
    std::fill(warped, warped + height, background_);
    std::fill(depth, depth + height, INFINITY);
    // Each stored column's lines are also stored in the reverse direction, (−r, α + π): its
    // rays see the far side, which a viewer above or below a row sees past the near side's
    // top or bottom. It is warped into the same column behind the near side (depth test).
    WarpStoredColumn(is[n], js[n], false, warped, depth);
    WarpStoredColumn(mosaics_ - 1 - is[n], (js[n] + angles_ / 2) % angles_, true, warped, depth);
  }
  BlendColumns(scratch.data(), weights, height, background_, column);
}

}  // namespace

template <typename DepthCode>
void OccmRenderer::WarpColumns(const IntermediateGeometry& g, const DepthCode* depth_codes) {
  const ColumnWarp<DepthCode> warp(occm_, options_, g, depth_codes, radius_m_, height_m_,
                                   depth_step_m_);
  ParallelFor(0, g.width,
              [&](std::int64_t c) { warp.RenderColumn(c, intermediate_.data() + c * g.height); });
}

void OccmRenderer::PostWarp(const PinholeCamera& camera, const IntermediateGeometry& g,
                            OccmView* view) const {
  const Intrinsics& k = camera.intrinsics();
  const std::uint8_t* bg = options_.background.data();
  const int width = g.width, height = g.height;
  const std::uint32_t* image = intermediate_.data();
  // Step 3: output pixel → intermediate pixel, h = F · R_ic · K⁻¹ · (x, y, 1) (a projective map),
  // for ideal pinholes incrementally along each scanline.
  Eigen::Matrix3d map = Eigen::Matrix3d::Identity();
  map(0, 0) = map(1, 1) = g.focal_px;
  map(0, 2) = -g.x0;
  map(1, 2) = -g.y0;
  map = map * g.intermediate_from_camera;
  Eigen::Matrix3d inverse_k = Eigen::Matrix3d::Identity();
  inverse_k(0, 0) = 1 / k.fx;
  inverse_k(1, 1) = 1 / k.fy;
  inverse_k(0, 2) = -k.cx / k.fx;
  inverse_k(1, 2) = -k.cy / k.fy;
  const Eigen::Matrix3d homography = map * inverse_k;
  const bool distorted = k.has_distortion();

  ParallelFor(0, k.height, [&](std::int64_t y) {
    std::uint8_t* out = view->color.row(int(y));
    std::uint8_t* mask = view->mask.row(int(y));
    const Vec3 step = homography.col(0);
    Vec3 h = homography * Vec3(0.5, double(y) + 0.5, 1.0);
    for (int x = 0; x < k.width; ++x, h += step) {
      Vec3 p = h;
      if (distorted) p = map * camera.PixelDirectionCam(x + 0.5, double(y) + 0.5);
      out[3 * x] = bg[0];
      out[3 * x + 1] = bg[1];
      out[3 * x + 2] = bg[2];
      mask[x] = 0;
      if (p.z() <= 0 || width == 0) continue;
      // Bilinear interpolation weighted by coverage, so colours do not bleed the background in.
      const double u = p.x() / p.z() - 0.5, v = p.y() / p.z() - 0.5;
      if (!(u > -1 && v > -1 && u < width && v < height)) continue;
      const int u0 = int(std::floor(u)), v0 = int(std::floor(v));
      const float fu = float(u - u0), fv = float(v - v0);
      float sum[3] = {0, 0, 0}, coverage = 0;
      for (int corner = 0; corner < 4; ++corner) {
        const int cu = u0 + (corner & 1), cv = v0 + (corner >> 1);
        if (cu < 0 || cv < 0 || cu >= width || cv >= height) continue;
        const std::uint32_t texel = image[std::size_t(cu) * height + cv];
        if ((texel >> 24) == 0) continue;
        const float weight = ((corner & 1) ? fu : 1 - fu) * ((corner >> 1) ? fv : 1 - fv) *
                             float(texel >> 24) / 255.f;
        coverage += weight;
        sum[0] += weight * float(texel & 0xff);
        sum[1] += weight * float((texel >> 8) & 0xff);
        sum[2] += weight * float((texel >> 16) & 0xff);
      }
      if (coverage < 0.5f) continue;
      const float scale = 1 / coverage;
      for (int ch = 0; ch < 3; ++ch) out[3 * x + ch] = std::uint8_t(sum[ch] * scale + 0.5f);
      mask[x] = 255;
    }
  });
}

ImageU8 OccmRenderer::IntermediateImage() const {
  ImageU8 image(intermediate_width_, intermediate_height_, 3);
  for (int c = 0; c < intermediate_width_; ++c) {
    for (int r = 0; r < intermediate_height_; ++r) {
      std::uint32_t texel = intermediate_[std::size_t(c) * intermediate_height_ + r];
      // What the view's mask holds: coverage ½ or more.
      if ((texel >> 24) < 128) texel = PackRgba(options_.background.data(), 0);
      std::uint8_t* p = image.pixel(c, r);
      p[0] = std::uint8_t(texel & 0xff);
      p[1] = std::uint8_t((texel >> 8) & 0xff);
      p[2] = std::uint8_t((texel >> 16) & 0xff);
    }
  }
  return image;
}

}  // namespace rayset::render

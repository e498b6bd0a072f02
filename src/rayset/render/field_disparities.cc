#include "rayset/render/field_disparities.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"
#include "rayset/core/progress.h"
#include "rayset/stereo/view_warps.h"

namespace rayset::render {

void FieldDisparityOptions::Check() const {
  multiview.schedule.Check();
  pairs.unambiguous.schedule.Check();
  range.Check();
  CheckInput(range_pairs > 0, "pairs for the disparity range ({}) must be positive", range_pairs);
  CheckInput(auto_min_disparity || auto_max_disparity ||
                 multiview.cost.min_disparity < multiview.cost.max_disparity,
             "disparity range [{}, {}]: the minimum must be below the maximum",
             multiview.cost.min_disparity, multiview.cost.max_disparity);
}

namespace {

constexpr float kNoValue = std::numeric_limits<float>::infinity();

// Up to `count` of `n` items spread evenly.
std::vector<std::size_t> Spread(std::size_t n, int count) {
  std::vector<std::size_t> picked;
  const std::size_t k = std::min(n, std::size_t(count));
  for (std::size_t i = 0; i < k; ++i) picked.push_back(i * n / k);
  return picked;
}

ImageU8 Transposed(const ImageU8& image) {
  cv::Mat out;
  cv::transpose(ToMat(image), out);
  return FromMat<std::uint8_t>(out);
}

// --------------------------------------------------------------------------------------------
// Planar fields: multi-view matching on the lattice.

// The field's horizontally adjacent views as rectified pairs (in a single column the vertically
// adjacent ones, transposed into `transposed`), and the largest disparity they can hold.
std::vector<stereo::RectifiedPairView> PlanarPairs(const CameraField& field,
                                                   const std::vector<ImageU8>& images,
                                                   bool vertical_pairs,
                                                   std::vector<ImageU8>* transposed, int* largest) {
  std::vector<stereo::RectifiedPairView> pairs;
  *largest = field.width() - 1;
  const auto index = [&](int c, int r) { return std::size_t(r) * field.columns() + c; };
  if (field.columns() > 1) {
    for (int r = 0; r < field.rows(); ++r)
      for (int c = 0; c + 1 < field.columns(); ++c)
        pairs.push_back({&images[index(c, r)], &images[index(c + 1, r)]});
  } else {
    for (int r = 0; r + 1 < field.rows(); ++r) {
      transposed->push_back(Transposed(images[index(0, r)]));
      transposed->push_back(Transposed(images[index(0, r + 1)]));
    }
    for (std::size_t i = 0; i + 1 < transposed->size(); i += 2)
      pairs.push_back({&(*transposed)[i], &(*transposed)[i + 1]});
  }
  if (vertical_pairs || field.columns() == 1) *largest = std::min(*largest, field.height() - 1);
  return pairs;
}

std::vector<ImageU8> ViewImages(const CameraField& field) {
  std::vector<ImageU8> images;
  for (const FieldView& view : field.views()) images.push_back(U8FromUnit(view.color));
  return images;
}

// The lattice of a planar field's cameras (exact, as multi-view matching needs it), which must
// agree with the views' grid cells.
stereo::PlanarFieldLattice PlanarLattice(const CameraField& field) {
  std::vector<PinholeCamera> cameras;
  std::vector<std::array<int, 2>> cells;
  for (const FieldView& view : field.views()) {
    cameras.push_back(view.camera);
    cells.push_back({view.column, view.row});
  }
  stereo::PlanarFieldLattice lattice;
  try {
    lattice = stereo::PlanarFieldLatticeFromCameras(cameras);
  } catch (const InputError& e) {
    throw InputError(fmt::format("not a planar grid: {}", e.what()));
  }
  stereo::CheckLatticeCells(lattice.warps, cells);
  return lattice;
}

FieldDisparities PlanarDisparities(const CameraField& field, const FieldDisparityOptions& options) {
  const stereo::PlanarFieldLattice lattice = PlanarLattice(field);
  const std::vector<ImageU8> images = ViewImages(field);

  FieldDisparities out;
  stereo::MultiviewResult result = stereo::MatchMultiview(images, lattice.warps, options.multiview);
  out.disparity_px = std::move(result.disparity_px);
  out.matched_px = std::move(result.matched_px);
  out.stages = std::move(result.stages);
  out.num_pairs = result.num_pairs;
  return out;
}

// --------------------------------------------------------------------------------------------
// Cylindrical fields: pairs rectified and matched both ways.

// Two horizontally adjacent views turned about their centres into one image plane
// perpendicular to their baseline, with one set of intrinsics.
struct RectifiedPair {
  const FieldView* left = nullptr;
  const FieldView* right = nullptr;
  // Rectified pixel (continuous coordinates) from a view's pixel, homogeneous.
  Mat3 rect_from_left, rect_from_right;
  // The rectified camera: K_n and the world-from-camera rotation, shared by both.
  Mat3 k_rect;
  Mat3 world_from_rect;
  double baseline = 0;
  ImageU8 left_image, right_image;
  // 255 where the rectified left image holds data.
  ImageU8 left_valid;
};

Mat3 KMatrix(double fx, double fy, double cx, double cy) {
  Mat3 k;
  k << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return k;
}

// The view's image resampled into the rectified image (bilinear; black outside the view).
ImageU8 Resample(const ImageU8& image, const Mat3& rect_from_view, int width, int height) {
  // OpenCV's pixel (i, j) is the continuous point (i + 0.5, j + 0.5).
  Mat3 shift, unshift;
  shift << 1, 0, 0.5, 0, 1, 0.5, 0, 0, 1;
  unshift << 1, 0, -0.5, 0, 1, -0.5, 0, 0, 1;
  const Mat3 m = unshift * rect_from_view * shift;
  cv::Mat h(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) h.at<double>(r, c) = m(r, c);
  cv::Mat out;
  cv::warpPerspective(ToMat(image), out, h, cv::Size(width, height), cv::INTER_LINEAR,
                      cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return FromMat<std::uint8_t>(out);
}

RectifiedPair Rectify(const FieldView& left, const FieldView& right) {
  RectifiedPair pair;
  pair.left = &left;
  pair.right = &right;
  const Vec3 baseline = right.camera.center() - left.camera.center();
  pair.baseline = baseline.norm();
  const Mat3 rl = left.camera.world_from_cam().linear(),
             rr = right.camera.world_from_cam().linear();
  // x along the baseline, y the cameras' mean image-down direction made perpendicular to it,
  // z = x × y (forward).
  const Vec3 x = baseline.normalized();
  const Vec3 down = rl.col(1) + rr.col(1);
  const Vec3 y = (down - down.dot(x) * x).normalized();
  pair.world_from_rect.col(0) = x;
  pair.world_from_rect.col(1) = y;
  pair.world_from_rect.col(2) = x.cross(y);
  CheckInput(pair.world_from_rect.col(2).dot(rl.col(2) + rr.col(2)) > 0,
             "views [{}, {}] and [{}, {}] cannot be rectified: the right one is not to the right",
             left.column, left.row, right.column, right.row);
  const Intrinsics& kl = left.camera.intrinsics();
  const Intrinsics& kr = right.camera.intrinsics();
  const double fx = 0.5 * (kl.fx + kr.fx), fy = 0.5 * (kl.fy + kr.fy);
  const Mat3 rect_from_world = pair.world_from_rect.transpose();
  // Both images' corners in the rectified plane (principal point at 0): the bounds.
  const auto to_rect = [&](const PinholeCamera& camera) {
    const Intrinsics& k = camera.intrinsics();
    return Mat3(KMatrix(fx, fy, 0, 0) * rect_from_world * camera.world_from_cam().linear() *
                KMatrix(k.fx, k.fy, k.cx, k.cy).inverse());
  };
  const Mat3 hl = to_rect(left.camera), hr = to_rect(right.camera);
  double min_x = INFINITY, min_y = INFINITY, max_x = -INFINITY, max_y = -INFINITY;
  for (const Mat3* h : {&hl, &hr})
    for (double cx : {0.0, double(kl.width)})
      for (double cy : {0.0, double(kl.height)}) {
        const Vec3 q = *h * Vec3(cx, cy, 1);
        CheckInput(q.z() > 0, "views [{}, {}] and [{}, {}] are turned too far apart to rectify",
                   left.column, left.row, right.column, right.row);
        min_x = std::min(min_x, q.x() / q.z());
        max_x = std::max(max_x, q.x() / q.z());
        min_y = std::min(min_y, q.y() / q.z());
        max_y = std::max(max_y, q.y() / q.z());
      }
  const int width = int(std::ceil(max_x - min_x)), height = int(std::ceil(max_y - min_y));
  CheckInput(width <= 2 * kl.width && height <= 2 * kl.height,
             "views [{}, {}] and [{}, {}] are turned too far apart to rectify", left.column,
             left.row, right.column, right.row);
  Mat3 offset;
  offset << 1, 0, -min_x, 0, 1, -min_y, 0, 0, 1;
  pair.k_rect = offset * KMatrix(fx, fy, 0, 0);
  pair.rect_from_left = offset * hl;
  pair.rect_from_right = offset * hr;
  pair.left_image = Resample(U8FromUnit(left.color), pair.rect_from_left, width, height);
  pair.right_image = Resample(U8FromUnit(right.color), pair.rect_from_right, width, height);
  pair.left_valid =
      Resample(ImageU8(kl.width, kl.height, 1, 255), pair.rect_from_left, width, height);
  return pair;
}

ImageU8 Mirrored(const ImageU8& image) {
  cv::Mat out;
  cv::flip(ToMat(image), out, 1);
  return FromMat<std::uint8_t>(out);
}

ImageF Mirrored(const ImageF& image) {
  cv::Mat out;
  cv::flip(ToMat(image), out, 1);
  return FromMat<float>(out);
}

// A rectified map read at continuous point (x, y): bilinear where the four samples agree within
// a pixel, else the nearest (no blend across a depth edge); +inf outside or without a value.
float SampleMap(const ImageF& map, double x, double y) {
  const double fx = x - 0.5, fy = y - 0.5;
  const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= map.width() || y0 + 1 >= map.height()) return kNoValue;
  const float a = map.at(x0, y0), b = map.at(x0 + 1, y0), c = map.at(x0, y0 + 1),
              d = map.at(x0 + 1, y0 + 1);
  const float lo = std::min({a, b, c, d}), hi = std::max({a, b, c, d});
  const float ax = float(fx - x0), ay = float(fy - y0);
  if (std::isfinite(hi) && hi - lo <= 1) {
    const float top = a + ax * (b - a), bottom = c + ax * (d - c);
    return top + ay * (bottom - top);
  }
  const float nearest[2][2] = {{a, b}, {c, d}};
  return nearest[ay >= 0.5f][ax >= 0.5f];
}

// The view's disparity map (d = f_x · B / z along its own axis, B the field's baseline) from the
// rectified map of its pair, whose disparities are f_rect · b / z_rect.
ImageF ViewFromRectified(const FieldView& view, const Mat3& rect_from_view,
                         const RectifiedPair& pair, const ImageF& rect_map, double field_baseline) {
  const Intrinsics& k = view.camera.intrinsics();
  // The view's camera frame from the rectified one, and K_n⁻¹.
  const Mat3 view_from_rect = view.camera.cam_from_world().linear() * pair.world_from_rect;
  const Mat3 k_rect_inv = pair.k_rect.inverse();
  const double scale = k.fx * field_baseline / (pair.k_rect(0, 0) * pair.baseline);
  ImageF out(k.width, k.height, 1, kNoValue);
  ParallelFor(0, k.height, [&](std::int64_t y) {
    for (int x = 0; x < k.width; ++x) {
      const Vec3 q = rect_from_view * Vec3(x + 0.5, double(y) + 0.5, 1);
      const Vec3 rect_point = q / q.z();
      const float d = SampleMap(rect_map, rect_point.x(), rect_point.y());
      if (!std::isfinite(d)) continue;
      // The point at rectified depth z_n = f_n b / d: its depth in the view is
      // z_n · (R K_n⁻¹ q).z, so d_view = scale · d / (R K_n⁻¹ q).z.
      const double depth_ratio = (view_from_rect * (k_rect_inv * rect_point)).z();
      if (depth_ratio > 0) out.at(x, int(y)) = float(scale * d / depth_ratio);
    }
  });
  return out;
}

// One view's values from the pair to its right (`a`) and to its left (`b`), either possibly
// empty: the mean where they agree within a pixel, else the farther (smaller) value.
void Fuse(const ImageF& a, const ImageF& b, ImageF* fused, ImageF* agreed) {
  const ImageF& some = a.empty() ? b : a;
  *fused = ImageF(some.width(), some.height(), 1, kNoValue);
  *agreed = ImageF(some.width(), some.height(), 1, kNoValue);
  for (int y = 0; y < some.height(); ++y)
    for (int x = 0; x < some.width(); ++x) {
      const float u = a.empty() ? kNoValue : a.at(x, y), v = b.empty() ? kNoValue : b.at(x, y);
      if (std::isfinite(u) && std::isfinite(v)) {
        const bool agree = std::abs(u - v) <= 1;
        fused->at(x, y) = agree ? 0.5f * (u + v) : std::min(u, v);
        if (agree) agreed->at(x, y) = fused->at(x, y);
      } else {
        fused->at(x, y) = std::isfinite(u) ? u : v;
        // A view at the end of an open cylinder has one pair: its values are all it has.
        if (a.empty() || b.empty()) agreed->at(x, y) = fused->at(x, y);
      }
    }
}

// The horizontally adjacent views of a cylindrical field, left to right (the last column and
// the first on a full turn).
std::vector<std::pair<const FieldView*, const FieldView*>> CylinderNeighbours(
    const CameraField& field) {
  const bool wraps = field.surface().periodic_columns() && field.columns() > 2;
  std::vector<std::pair<const FieldView*, const FieldView*>> neighbours;
  for (int r = 0; r < field.rows(); ++r)
    for (int c = 0; c + (wraps ? 0 : 1) < field.columns(); ++c)
      neighbours.push_back({&field.view(c, r), &field.view((c + 1) % field.columns(), r)});
  CheckInput(!neighbours.empty(), "a cylindrical camera field needs two columns to match");
  return neighbours;
}

std::vector<stereo::RectifiedPairView> RectifiedViews(const std::vector<RectifiedPair>& pairs,
                                                      int* largest) {
  std::vector<stereo::RectifiedPairView> views;
  *largest = std::numeric_limits<int>::max();
  for (const RectifiedPair& pair : pairs) {
    views.push_back({&pair.left_image, &pair.right_image, &pair.left_valid});
    *largest = std::min(*largest, pair.left_image.width() - 1);
  }
  return views;
}

FieldDisparities CylindricalDisparities(const CameraField& field,
                                        const FieldDisparityOptions& options,
                                        const char* progress_label) {
  std::vector<RectifiedPair> pairs;
  for (const auto& [left, right] : CylinderNeighbours(field))
    pairs.push_back(Rectify(*left, *right));
  stereo::DenseMatchingOptions dense = options.pairs;
  dense.unambiguous.cost = options.multiview.cost;
  int largest = 0;
  RectifiedViews(pairs, &largest);
  dense.Check(largest + 1);
  FieldDisparities out;

  // Per view: the map from the pair to its right, and from the pair to its left.
  const std::size_t n = field.views().size();
  std::vector<ImageF> from_right(n), from_left(n);
  Progress progress(progress_label, std::int64_t(pairs.size()));
  for (const RectifiedPair& pair : pairs) {
    const stereo::StereoResult forward =
        stereo::MatchDense(pair.left_image, pair.right_image, dense);
    const stereo::StereoResult backward =
        stereo::MatchDense(Mirrored(pair.right_image), Mirrored(pair.left_image), dense);
    const std::size_t l = std::size_t(pair.left->row * field.columns() + pair.left->column);
    const std::size_t r = std::size_t(pair.right->row * field.columns() + pair.right->column);
    from_right[l] = ViewFromRectified(*pair.left, pair.rect_from_left, pair,
                                      forward.left_disparity_px, field.baseline());
    from_left[r] = ViewFromRectified(*pair.right, pair.rect_from_right, pair,
                                     Mirrored(backward.left_disparity_px), field.baseline());
    progress.Advance();
  }
  out.num_pairs = int(pairs.size());
  out.disparity_px.resize(n);
  out.matched_px.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    Fuse(from_right[i], from_left[i], &out.disparity_px[i], &out.matched_px[i]);
  return out;
}

}  // namespace

stereo::DisparityRangeEstimate EstimateFieldDisparityRange(const CameraField& field,
                                                           const FieldDisparityOptions& options) {
  options.Check();
  std::vector<stereo::RectifiedPairView> pairs;
  int largest = 0;
  std::vector<ImageU8> images, transposed;
  std::vector<RectifiedPair> rectified;
  if (field.surface().kind() == "plane") {
    images = ViewImages(field);
    pairs = PlanarPairs(field, images, options.multiview.vertical_pairs, &transposed, &largest);
  } else {
    const auto neighbours = CylinderNeighbours(field);
    for (std::size_t i : Spread(neighbours.size(), options.range_pairs))
      rectified.push_back(Rectify(*neighbours[i].first, *neighbours[i].second));
    pairs = RectifiedViews(rectified, &largest);
  }
  std::vector<stereo::RectifiedPairView> sample;
  for (std::size_t i : Spread(pairs.size(), options.range_pairs)) sample.push_back(pairs[i]);
  return stereo::EstimateDisparityRange(sample, largest, options.range);
}

FieldDisparityOptions ResolveFieldDisparityRange(
    const CameraField& field, const FieldDisparityOptions& options,
    std::optional<stereo::DisparityRangeEstimate>* estimate) {
  options.Check();
  CheckInput(field.views().size() >= 2, "a camera field needs at least 2 views, it has {}",
             field.views().size());
  if (field.surface().kind() == "plane") PlanarLattice(field);
  FieldDisparityOptions resolved = options;
  resolved.auto_min_disparity = resolved.auto_max_disparity = false;
  if (!options.auto_min_disparity && !options.auto_max_disparity) return resolved;
  const stereo::DisparityRangeEstimate found = EstimateFieldDisparityRange(field, options);
  stereo::MatchingCostOptions& cost = resolved.multiview.cost;
  if (options.auto_min_disparity) cost.min_disparity = found.min_disparity;
  if (options.auto_max_disparity) cost.max_disparity = found.max_disparity;
  cost.max_disparity = std::max(cost.max_disparity, cost.min_disparity + 1);
  if (estimate != nullptr) *estimate = found;
  return resolved;
}

FieldDisparities ComputeFieldDisparities(const CameraField& field,
                                         const FieldDisparityOptions& options,
                                         const char* progress_label) {
  std::optional<stereo::DisparityRangeEstimate> estimate;
  const FieldDisparityOptions resolved = ResolveFieldDisparityRange(field, options, &estimate);
  const stereo::MatchingCostOptions& cost = resolved.multiview.cost;
  FieldDisparities out = field.surface().kind() == "plane"
                             ? PlanarDisparities(field, resolved)
                             : CylindricalDisparities(field, resolved, progress_label);
  out.estimate = estimate;
  out.min_disparity = cost.min_disparity;
  out.max_disparity = cost.max_disparity;
  out.warnings = stereo::RangeEndWarnings(
      stereo::CountRangeEnds(out.matched_px, cost.min_disparity, cost.max_disparity),
      cost.min_disparity, cost.max_disparity);
  return out;
}

}  // namespace rayset::render

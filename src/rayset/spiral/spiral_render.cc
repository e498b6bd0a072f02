#include "rayset/spiral/spiral_render.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rayset/core/error.h"
#include "rayset/core/image_metrics.h"
#include "rayset/core/parallel.h"

namespace rayset::spiral {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Narrows [t_enter, t_exit] to where a0 + t · da lies in [lo, hi].
bool ClipAxis(double a0, double da, double lo, double hi, double* t_enter, double* t_exit) {
  if (da == 0) return a0 >= lo && a0 <= hi;
  double t0 = (lo - a0) / da, t1 = (hi - a0) / da;
  if (t0 > t1) std::swap(t0, t1);
  *t_enter = std::max(*t_enter, t0);
  *t_exit = std::min(*t_exit, t1);
  return *t_enter <= *t_exit;
}

// 2D DDA (Amanatides and Woo): the cells of a unit grid that the line (x0 + t dx, y0 + t dy)
// crosses for t in [t_begin, t_end], within the cells [x_lo, x_hi] × [y_lo, y_hi]. The line lies
// in cell (ix, iy) for t in [t_a, t_b].
class GridWalk {
 public:
  GridWalk(double x0, double dx, double y0, double dy, double t_begin, double t_end, int x_lo,
           int x_hi, int y_lo, int y_hi)
      : t_a(t_begin), t_end_(t_end), x_lo_(x_lo), x_hi_(x_hi), y_lo_(y_lo), y_hi_(y_hi) {
    const double t_start = t_begin + 1e-9 * std::max(1.0, t_end - t_begin);
    ix = std::clamp(int(std::floor(x0 + t_start * dx)), x_lo, x_hi);
    iy = std::clamp(int(std::floor(y0 + t_start * dy)), y_lo, y_hi);
    step_x_ = dx > 0 ? 1 : -1;
    step_y_ = dy > 0 ? 1 : -1;
    delta_x_ = dx != 0 ? std::abs(1 / dx) : kInfinity;
    delta_y_ = dy != 0 ? std::abs(1 / dy) : kInfinity;
    next_x_ = dx > 0 ? (ix + 1 - x0) / dx : dx < 0 ? (ix - x0) / dx : kInfinity;
    next_y_ = dy > 0 ? (iy + 1 - y0) / dy : dy < 0 ? (iy - y0) / dy : kInfinity;
    t_b = std::min({next_x_, next_y_, t_end});
  }

  // Moves to the next cell; false past t_end or out of the cells.
  bool Advance() {
    if (t_b >= t_end_) return false;
    if (next_x_ < next_y_) {
      ix += step_x_;
      next_x_ += delta_x_;
      if (ix < x_lo_ || ix > x_hi_) return false;
    } else {
      iy += step_y_;
      next_y_ += delta_y_;
      if (iy < y_lo_ || iy > y_hi_) return false;
    }
    t_a = t_b;
    t_b = std::min({next_x_, next_y_, t_end_});
    return true;
  }

  int ix = 0, iy = 0;
  double t_a = 0, t_b = 0;

 private:
  double t_end_;
  int x_lo_, x_hi_, y_lo_, y_hi_;
  int step_x_ = 1, step_y_ = 1;
  double delta_x_ = kInfinity, delta_y_ = kInfinity, next_x_ = kInfinity, next_y_ = kInfinity;
};

}  // namespace

void SpiralRenderOptions::Check() const {
  CheckInput(std::isfinite(depth_tolerance_px) && depth_tolerance_px >= 0,
             "depth tolerance {} px must be finite and non-negative", depth_tolerance_px);
}

SpiralRenderer::SpiralRenderer(const SpiralObject& object) : object_(object) {
  for (const SpiralTextureData& texture : object.textures) {
    const raysets::SpiralTexture& geometry = texture.geometry;
    TextureFrame frame;
    frame.local_from_world = geometry.world_from_local().transpose();
    frame.origin = geometry.rectangle().origin;
    frame.width_m = geometry.rectangle().a_axis.norm();
    frame.height_m = geometry.rectangle().b_axis.norm();
    frame.pitch_x_m = frame.width_m / geometry.width_px();
    frame.pitch_y_m = frame.height_m / geometry.height_px();
    CheckInput(texture.ldi.width == geometry.width_px() &&
                   texture.ldi.height == geometry.height_px() &&
                   int(texture.vd.size()) == geometry.directions().count(),
               "spiral texture: layered depth image or view-dependent images do not match its "
               "{}x{} resolution and {} directions",
               geometry.width_px(), geometry.height_px(), geometry.directions().count());
    const LayeredDepthImage& ldi = texture.ldi;
    frame.code_m = ldi.max_depth_m / 256;
    frame.blocks_x = (ldi.width + kBlockPx - 1) / kBlockPx;
    frame.blocks_y = (ldi.height + kBlockPx - 1) / kBlockPx;
    frame.block_low.assign(std::size_t(frame.blocks_x) * frame.blocks_y, 255);
    frame.block_high.assign(frame.block_low.size(), 0);
    for (int y = 0; y < ldi.height; ++y) {
      for (int x = 0; x < ldi.width; ++x) {
        const std::size_t p = std::size_t(y) * ldi.width + x;
        const std::size_t b = std::size_t(y / kBlockPx) * frame.blocks_x + x / kBlockPx;
        for (std::uint32_t l = ldi.offsets[p]; l < ldi.offsets[p + 1]; ++l) {
          frame.block_low[b] = std::min(frame.block_low[b], ldi.depth_code[l]);
          frame.block_high[b] = std::max(frame.block_high[b], ldi.depth_code[l]);
          frame.low = std::min(frame.low, ldi.depth_code[l]);
          frame.high = std::max(frame.high, ldi.depth_code[l]);
        }
      }
    }
    for (int q = 0; q < geometry.directions().count(); ++q) {
      const raysets::AdaptiveScale scale =
          raysets::AdaptiveScaleFor(geometry.directions().direction(q));
      frame.scale_x.push_back(scale.x);
      frame.scale_y.push_back(scale.y);
    }
    frames_.push_back(std::move(frame));
  }
}

SpiralRenderer::DepthWindows SpiralRenderer::WindowsFor(int index, double tolerance_px) const {
  const TextureFrame& frame = frames_[index];
  const LayeredDepthImage& ldi = object_.textures[index].ldi;
  const double tolerance_m =
      tolerance_px * std::max(frame.pitch_x_m, frame.pitch_y_m) + 0.5 * frame.code_m;
  DepthWindows windows;
  // Parallel: the depth code itself, −z / code − ½. Perspective: −1 / (h − z), h the centre's
  // height, linear along the ray's image in the LDI as the pixel coordinates are.
  const auto coordinate = [&](double depth_m) {
    return ldi.centre_local ? -1 / std::max(ldi.centre_local->z() + depth_m, 1e-12)
                            : depth_m / frame.code_m - 0.5;
  };
  for (int code = 0; code < 256; ++code) {
    const double depth_m = (code + 0.5) * frame.code_m;
    windows.centre[code] = coordinate(depth_m);
    windows.low[code] = coordinate(depth_m - tolerance_m);
    windows.high[code] = coordinate(depth_m + tolerance_m);
  }
  windows.near = coordinate(0);
  windows.far = coordinate(ldi.max_depth_m);
  return windows;
}

void SpiralRenderer::March(int index, const Vec3& o, const Vec3& r, const DepthWindows& windows,
                           Hit* hit) const {
  const TextureFrame& frame = frames_[index];
  const LayeredDepthImage& ldi = object_.textures[index].ldi;
  if (frame.low > frame.high) return;
  // The ray as a line in the LDI, X = x0 + s dx pixels across, Y likewise, depth coordinate
  // (WindowsFor) d0 + s dd, over a parameter s that grows along the ray; t(s) the ray's own.
  double x0, dx, y0, dy, d0, dd, s_enter, s_exit;
  double a0 = 0, a1 = 0;  // perspective: h − z = a0 + a1 t, and s = −1 / (h − z)
  if (!ldi.centre_local) {
    x0 = o.x() / frame.pitch_x_m, dx = r.x() / frame.pitch_x_m;
    y0 = o.y() / frame.pitch_y_m, dy = r.y() / frame.pitch_y_m;
    d0 = -o.z() / frame.code_m - 0.5, dd = -r.z() / frame.code_m;
    s_enter = 0;
    s_exit = hit->t;
  } else {
    const Vec3& c = *ldi.centre_local;
    a0 = c.z() - o.z(), a1 = -r.z();
    if (a1 <= 1e-9) return;
    // From where the ray passes below the rectangle's plane; then the image of the ray is the
    // line through the centre's projections: x(s) = c + h (b0 − b1 a0 / a1)(−s) + h b1 / a1.
    const double t_enter = std::max(0.0, o.z() / a1);
    s_enter = -1 / (a0 + a1 * t_enter);
    s_exit = std::isfinite(hit->t) ? -1 / (a0 + a1 * hit->t) : 0.0;
    x0 = (c.x() + c.z() * r.x() / a1) / frame.pitch_x_m;
    dx = -c.z() * ((o.x() - c.x()) - r.x() * a0 / a1) / frame.pitch_x_m;
    y0 = (c.y() + c.z() * r.y() / a1) / frame.pitch_y_m;
    dy = -c.z() * ((o.y() - c.y()) - r.y() * a0 / a1) / frame.pitch_y_m;
    d0 = 0, dd = 1;
  }
  const auto ray_t = [&](double s) { return ldi.centre_local ? (-1 / s - a0) / a1 : s; };
  // The box: the rectangle over the depths its layers span, widened by the tolerance.
  if (!ClipAxis(x0, dx, 0, ldi.width, &s_enter, &s_exit) ||
      !ClipAxis(y0, dy, 0, ldi.height, &s_enter, &s_exit) ||
      !ClipAxis(d0, dd, windows.near, windows.far, &s_enter, &s_exit) ||
      !ClipAxis(d0, dd, windows.low[frame.low], windows.high[frame.high], &s_enter, &s_exit))
    return;
  // Whether the window [low, high] meets the ray's depth coordinates over [s_a, s_b].
  const auto overlaps = [&](double s_a, double s_b, double low, double high) {
    const double da = d0 + s_a * dd, db = d0 + s_b * dd;
    return std::min(da, db) <= high && std::max(da, db) >= low;
  };
  // Blocks whose layers' codes the ray misses are crossed without reading their pixels.
  GridWalk block(x0 / kBlockPx, dx / kBlockPx, y0 / kBlockPx, dy / kBlockPx, s_enter, s_exit, 0,
                 frame.blocks_x - 1, 0, frame.blocks_y - 1);
  do {
    const std::size_t b = std::size_t(block.iy) * frame.blocks_x + block.ix;
    if (frame.block_low[b] > frame.block_high[b] ||
        !overlaps(block.t_a, block.t_b, windows.low[frame.block_low[b]],
                  windows.high[frame.block_high[b]]))
      continue;
    const int x_lo = block.ix * kBlockPx, y_lo = block.iy * kBlockPx;
    GridWalk pixel(x0, dx, y0, dy, block.t_a, block.t_b, x_lo,
                   std::min(x_lo + kBlockPx, ldi.width) - 1, y_lo,
                   std::min(y_lo + kBlockPx, ldi.height) - 1);
    do {
      const std::size_t p = std::size_t(pixel.iy) * ldi.width + pixel.ix;
      const std::uint32_t first = ldi.offsets[p], last = ldi.offsets[p + 1];
      if (first == last) continue;
      const double da = d0 + pixel.t_a * dd, db = d0 + pixel.t_b * dd;
      const double low = std::min(da, db), high = std::max(da, db);
      double best_s = kInfinity;
      int best_layer = -1;
      for (std::uint32_t l = first; l < last; ++l) {
        const std::uint8_t code = ldi.depth_code[l];
        if (windows.high[code] < low || windows.low[code] > high) continue;
        const double s = dd != 0
                             ? std::clamp((windows.centre[code] - d0) / dd, pixel.t_a, pixel.t_b)
                             : pixel.t_a;
        if (s < best_s) {
          best_s = s;
          best_layer = int(l);
        }
      }
      if (best_layer >= 0) {
        const double t = ray_t(best_s);
        if (t < hit->t) *hit = {t, index, best_layer};
        return;
      }
    } while (pixel.Advance());
  } while (block.Advance());
}

void SpiralRenderer::Diffuse(const Hit& hit, const Vec3& p, double tolerance_px,
                             float rgb[3]) const {
  const TextureFrame& frame = frames_[hit.texture];
  const LayeredDepthImage& ldi = object_.textures[hit.texture].ldi;
  const double tolerance =
      tolerance_px * std::max(frame.pitch_x_m, frame.pitch_y_m) / frame.code_m + 0.5;
  const double code = -p.z() / frame.code_m - 0.5;
  // Bilinear weights over the four pixel centres around the hit.
  const Vec2 on_rect = ldi.ImagePoint(p);
  const double u = on_rect.x() / frame.pitch_x_m - 0.5, v = on_rect.y() / frame.pitch_y_m - 0.5;
  const int x0 = int(std::floor(u)), y0 = int(std::floor(v));
  const double fx = u - x0, fy = v - y0;
  double sum[3] = {0, 0, 0}, total = 0;
  for (int corner = 0; corner < 4; ++corner) {
    const int x = x0 + (corner & 1), y = y0 + (corner >> 1);
    const double weight = ((corner & 1) ? fx : 1 - fx) * ((corner >> 1) ? fy : 1 - fy);
    if (x < 0 || y < 0 || x >= ldi.width || y >= ldi.height || weight <= 0) continue;
    // The pixel's layer nearest the hit in depth, if it is the same surface.
    const std::size_t pixel = std::size_t(y) * ldi.width + x;
    int nearest = -1;
    double nearest_error = tolerance;
    for (std::uint32_t l = ldi.offsets[pixel]; l < ldi.offsets[pixel + 1]; ++l) {
      const double error = std::abs(ldi.depth_code[l] - code);
      if (error <= nearest_error) {
        nearest_error = error;
        nearest = int(l);
      }
    }
    if (nearest < 0) continue;
    for (int c = 0; c < 3; ++c) sum[c] += weight * ldi.rgb[3 * nearest + c];
    total += weight;
  }
  for (int c = 0; c < 3; ++c)
    rgb[c] = total > 0 ? float(sum[c] / total) : float(ldi.rgb[3 * hit.layer + c]);
}

SpiralRenderer::TextureView SpiralRenderer::ViewOf(int index, const PinholeCamera& camera,
                                                   double tolerance_px) const {
  const TextureFrame& frame = frames_[index];
  const int width = camera.width(), height = camera.height();
  TextureView view;
  view.origin = frame.local_from_world * (camera.center() - frame.origin);
  view.local_from_cam = frame.local_from_world * camera.world_from_cam().linear();
  if (frame.low > frame.high) return view;
  const double tolerance_m =
      tolerance_px * std::max(frame.pitch_x_m, frame.pitch_y_m) + 0.5 * frame.code_m;
  const double far_m = (frame.high + 0.5) * frame.code_m + tolerance_m;
  double x_min = kInfinity, x_max = -kInfinity, y_min = kInfinity, y_max = -kInfinity;
  bool bounded = !camera.intrinsics().has_distortion();
  for (int corner = 0; corner < 8 && bounded; ++corner) {
    Vec3 local((corner & 1) * frame.width_m, (corner >> 1 & 1) * frame.height_m, 0.0);
    if (corner & 4) {
      // The far face of the LDI's box, or of its frustum from the centre of projection.
      const std::optional<Vec3>& centre = object_.textures[index].ldi.centre_local;
      local = centre ? Vec3(*centre + (centre->z() + far_m) / centre->z() * (local - *centre))
                     : Vec3(local.x(), local.y(), -far_m);
    }
    Vec2 pixel;
    bounded = camera.Project(frame.origin + frame.local_from_world.transpose() * local, &pixel);
    x_min = std::min(x_min, pixel.x());
    x_max = std::max(x_max, pixel.x());
    y_min = std::min(y_min, pixel.y());
    y_max = std::max(y_max, pixel.y());
  }
  view.x_lo = bounded ? std::max(0, int(std::floor(x_min)) - 1) : 0;
  view.x_hi = bounded ? std::min(width - 1, int(std::ceil(x_max)) + 1) : width - 1;
  view.y_lo = bounded ? std::max(0, int(std::floor(y_min)) - 1) : 0;
  view.y_hi = bounded ? std::min(height - 1, int(std::ceil(y_max)) + 1) : height - 1;
  return view;
}

int SpiralRenderer::SourceTexture(const std::vector<std::pair<double, int>>& order,
                                  const std::vector<TextureView>& views,
                                  const std::vector<Vec3>& directions, double t) const {
  for (const auto& [cosine, i] : order) {
    const Vec3 p = views[i].origin + t * directions[i];
    const double back = p.z() / directions[i].z();
    const double ex = p.x() - back * directions[i].x(), ey = p.y() - back * directions[i].y();
    const double slack = 1e-6 * frames_[i].width_m;
    if (ex >= -slack && ex <= frames_[i].width_m + slack && ey >= -slack &&
        ey <= frames_[i].height_m + slack)
      return i;
  }
  return order.front().second;
}

void SpiralRenderer::ViewDependent(int source, const Vec3& p, const Vec3& direction,
                                   float rgb[3]) const {
  const TextureFrame& frame = frames_[source];
  const SpiralTextureData& texture = object_.textures[source];
  const raysets::SpiralDirections& spiral = texture.geometry.directions();
  const raysets::SpiralDirections::Neighbours around = spiral.Nearest4(-direction);
  float vd[3] = {0, 0, 0};
  for (int n = 0; n < 4; ++n) {
    if (around.weight[n] == 0) continue;
    const int q = around.sample[n];
    // Depth correction: the hit projected along the sample's direction onto the rectangle.
    const Vec3& d = spiral.direction(q);
    const double s = -p.z() / std::max(d.z(), 1e-9);
    const double u = (p.x() + s * d.x()) / frame.pitch_x_m * frame.scale_x[q];
    const double v = (p.y() + s * d.y()) / frame.pitch_y_m * frame.scale_y[q];
    float sample[3];
    texture.vd[q].SampleBilinear(u, v, sample);
    for (int c = 0; c < 3; ++c) vd[c] += around.weight[n] * sample[c];
  }
  for (int c = 0; c < 3; ++c) rgb[c] += vd[c] - object_.zero_rgb[c];
}

void SpiralRenderer::Render(const PinholeCamera& camera, const SpiralRenderOptions& options,
                            ImageU8* rgb, ImageU8* mask) const {
  options.Check();
  const int width = camera.width(), height = camera.height();
  *rgb = ImageU8(width, height, 3, 0);
  if (mask) *mask = ImageU8(width, height, 1, 0);
  const int count = int(frames_.size());
  std::vector<TextureView> views;
  std::vector<DepthWindows> windows;
  for (int i = 0; i < count; ++i) windows.push_back(WindowsFor(i, options.depth_tolerance_px));
  for (int i = 0; i < count; ++i) views.push_back(ViewOf(i, camera, options.depth_tolerance_px));
  ParallelFor(0, height, [&](std::int64_t y) {
    std::vector<std::pair<double, int>> order;
    std::vector<Vec3> directions(count);
    for (int x = 0; x < width; ++x) {
      const Vec3 direction_cam = camera.PixelDirectionCam(x + 0.5, y + 0.5);
      // Textures facing the viewer whose box the ray may enter, the most frontal first: their
      // front-facing layers hold what the ray can meet.
      order.clear();
      for (int i = 0; i < count; ++i) {
        const TextureView& view = views[i];
        if (x < view.x_lo || x > view.x_hi || y < view.y_lo || y > view.y_hi) continue;
        directions[i] = view.local_from_cam * direction_cam;
        if (directions[i].z() < 0) order.push_back({directions[i].z(), i});
      }
      if (order.empty()) continue;
      std::sort(order.begin(), order.end());
      // Step 1 (4.2.5): the view-independent component by backward search.
      Hit hit{kInfinity, -1, -1};
      for (const auto& [cosine, i] : order)
        March(i, views[i].origin, directions[i], windows[i], &hit);
      if (hit.texture < 0) continue;
      float colour[3];
      Diffuse(hit, views[hit.texture].origin + hit.t * directions[hit.texture],
              options.depth_tolerance_px, colour);
      if (options.view_dependent) {
        // Step 2: the texture whose rectangle the ray enters sampled the hit from this side.
        const int source = SourceTexture(order, views, directions, hit.t);
        ViewDependent(source, views[source].origin + hit.t * directions[source], directions[source],
                      colour);
      }
      std::uint8_t* out = rgb->pixel(x, int(y));
      for (int c = 0; c < 3; ++c)
        out[c] = std::uint8_t(std::clamp(std::lround(colour[c]), 0L, 255L));
      if (mask) mask->at(x, int(y)) = 255;
    }
  });
}

double ObjectPsnr(const ImageU8& image, const ImageU8& truth,
                  const Image<std::int32_t>& object_ids) {
  ImageU8 mask(object_ids.width(), object_ids.height(), 1);
  for (int y = 0; y < mask.height(); ++y)
    for (int x = 0; x < mask.width(); ++x) mask.at(x, y) = object_ids.at(x, y) >= 0 ? 255 : 0;
  return ImagePsnrDb(image, truth, &mask);
}

}  // namespace rayset::spiral

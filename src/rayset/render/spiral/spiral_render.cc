#include "rayset/render/spiral/spiral_render.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rayset/core/error.h"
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
    for (int q = 0; q < geometry.directions().count(); ++q) {
      const raysets::AdaptiveScale scale =
          raysets::AdaptiveScaleFor(geometry.directions().direction(q));
      frame.scale_x.push_back(scale.x);
      frame.scale_y.push_back(scale.y);
    }
    frames_.push_back(std::move(frame));
  }
}

void SpiralRenderer::March(int index, const Vec3& o, const Vec3& r, double tolerance_px,
                           Hit* hit) const {
  const TextureFrame& frame = frames_[index];
  const LayeredDepthImage& ldi = object_.textures[index].ldi;
  // In pixels across the rectangle and metres of depth below it: X = x / pitch, D = −z.
  const double x0 = o.x() / frame.pitch_x_m, dx = r.x() / frame.pitch_x_m;
  const double y0 = o.y() / frame.pitch_y_m, dy = r.y() / frame.pitch_y_m;
  const double d0 = -o.z(), dd = -r.z();
  double t_enter = 0, t_exit = hit->t;
  if (!ClipAxis(x0, dx, 0, ldi.width, &t_enter, &t_exit) ||
      !ClipAxis(y0, dy, 0, ldi.height, &t_enter, &t_exit) ||
      !ClipAxis(d0, dd, 0, ldi.max_depth_m, &t_enter, &t_exit))
    return;
  const double tolerance_m =
      tolerance_px * std::max(frame.pitch_x_m, frame.pitch_y_m) + 0.5 * ldi.max_depth_m / 256;
  // 2D DDA over the pixels the ray crosses between t_enter and t_exit.
  const double t_mid = t_enter + 1e-9 * std::max(1.0, t_exit - t_enter);
  int ix = std::clamp(int(std::floor(x0 + t_mid * dx)), 0, ldi.width - 1);
  int iy = std::clamp(int(std::floor(y0 + t_mid * dy)), 0, ldi.height - 1);
  const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
  const double delta_x = dx != 0 ? std::abs(1 / dx) : kInfinity;
  const double delta_y = dy != 0 ? std::abs(1 / dy) : kInfinity;
  double next_x = dx > 0 ? (ix + 1 - x0) / dx : dx < 0 ? (ix - x0) / dx : kInfinity;
  double next_y = dy > 0 ? (iy + 1 - y0) / dy : dy < 0 ? (iy - y0) / dy : kInfinity;
  double t_a = t_enter;
  for (;;) {
    const double t_b = std::min({next_x, next_y, t_exit});
    const std::size_t p = std::size_t(iy) * ldi.width + ix;
    const std::uint32_t first = ldi.offsets[p], last = ldi.offsets[p + 1];
    if (first != last) {
      const double da = d0 + t_a * dd, db = d0 + t_b * dd;
      const double lo = std::min(da, db) - tolerance_m, hi = std::max(da, db) + tolerance_m;
      double best_t = kInfinity;
      int best_layer = -1;
      for (std::uint32_t l = first; l < last; ++l) {
        const double depth = ldi.Depth(int(l));
        if (depth < lo || depth > hi) continue;
        const double t = dd != 0 ? std::clamp((depth - d0) / dd, t_a, t_b) : t_a;
        if (t < best_t) {
          best_t = t;
          best_layer = int(l);
        }
      }
      if (best_layer >= 0) {
        if (best_t < hit->t) *hit = {best_t, index, best_layer};
        return;
      }
    }
    if (t_b >= t_exit) return;
    if (next_x < next_y) {
      ix += step_x;
      next_x += delta_x;
      if (ix < 0 || ix >= ldi.width) return;
    } else {
      iy += step_y;
      next_y += delta_y;
      if (iy < 0 || iy >= ldi.height) return;
    }
    t_a = t_b;
  }
}

void SpiralRenderer::Render(const PinholeCamera& camera, const SpiralRenderOptions& options,
                            ImageU8* rgb, ImageU8* mask) const {
  options.Check();
  const int width = camera.width(), height = camera.height();
  *rgb = ImageU8(width, height, 3, 0);
  if (mask) *mask = ImageU8(width, height, 1, 0);
  const int count = int(frames_.size());
  ParallelFor(0, height, [&](std::int64_t y) {
    std::vector<std::pair<double, int>> order;
    std::vector<Vec3> origins(count), directions(count);
    for (int x = 0; x < width; ++x) {
      const Ray ray = camera.PixelRay(x + 0.5, y + 0.5);
      // Textures facing the viewer, the most frontal first: their front-facing layers hold what
      // the ray can meet.
      order.clear();
      for (int i = 0; i < count; ++i) {
        const TextureFrame& frame = frames_[i];
        origins[i] = frame.local_from_world * (ray.origin - frame.origin);
        directions[i] = frame.local_from_world * ray.direction;
        if (directions[i].z() < 0) order.push_back({directions[i].z(), i});
      }
      std::sort(order.begin(), order.end());
      // Step 1 (4.2.5): the view-independent component by backward search.
      Hit hit{kInfinity, -1, -1};
      for (const auto& [cosine, i] : order)
        March(i, origins[i], directions[i], options.depth_tolerance_px, &hit);
      if (hit.texture < 0) continue;
      const LayeredDepthImage& ldi = object_.textures[hit.texture].ldi;
      float colour[3] = {float(ldi.rgb[3 * hit.layer]), float(ldi.rgb[3 * hit.layer + 1]),
                         float(ldi.rgb[3 * hit.layer + 2])};
      if (options.view_dependent) {
        // Step 2: the texture whose rectangle the ray enters sampled the hit from this side.
        int source = order.front().second;
        for (const auto& [cosine, i] : order) {
          const Vec3 p = origins[i] + hit.t * directions[i];
          const double back = p.z() / directions[i].z();
          const double ex = p.x() - back * directions[i].x(), ey = p.y() - back * directions[i].y();
          const double slack = 1e-6 * frames_[i].width_m;
          if (ex >= -slack && ex <= frames_[i].width_m + slack && ey >= -slack &&
              ey <= frames_[i].height_m + slack) {
            source = i;
            break;
          }
        }
        const TextureFrame& frame = frames_[source];
        const SpiralTextureData& texture = object_.textures[source];
        const raysets::SpiralDirections& spiral = texture.geometry.directions();
        const Vec3 p = origins[source] + hit.t * directions[source];
        const raysets::SpiralDirections::Neighbours around = spiral.Nearest4(-directions[source]);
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
        for (int c = 0; c < 3; ++c) colour[c] += vd[c] - object_.zero_rgb[c];
      }
      std::uint8_t* out = rgb->pixel(x, int(y));
      for (int c = 0; c < 3; ++c)
        out[c] = std::uint8_t(std::clamp(std::lround(colour[c]), 0L, 255L));
      if (mask) mask->at(x, int(y)) = 255;
    }
  });
}

}  // namespace rayset::spiral

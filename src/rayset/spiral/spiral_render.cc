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

SpiralRenderer::SpiralRenderer(const SpiralObject& object, const LdiSurfaceOptions& surface)
    : object_(object) {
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
    frame.code_m = ldi.max_depth_m / kDepthCodes;
    frame.surface = TriangulateLayers(ldi, frame.pitch_x_m, frame.pitch_y_m, surface);
    // Parallel: the depth in codes, −z / code − ½. Perspective: −1 / (h − z), h the centre's
    // height, linear along the ray's image in the LDI as the pixel coordinates are.
    const auto coordinate = [&](double depth_m) {
      return ldi.centre_local ? -1 / std::max(ldi.centre_local->z() + depth_m, 1e-12)
                              : depth_m / frame.code_m - 0.5;
    };
    for (int l = 0; l < ldi.num_layers(); ++l) {
      frame.layer_coordinate.push_back(coordinate(ldi.Depth(l)));
      frame.deepest_m = std::max(frame.deepest_m, ldi.Depth(l));
    }
    frame.near = coordinate(0);
    frame.far = coordinate(ldi.max_depth_m);
    const LdiSurface& mesh = frame.surface;
    for (const LdiTriangle& triangle : mesh.triangles) {
      frame.planes.push_back(TrianglePlane(triangle, {frame.layer_coordinate[triangle.layer[0]],
                                                      frame.layer_coordinate[triangle.layer[1]],
                                                      frame.layer_coordinate[triangle.layer[2]]}));
    }
    frame.blocks_x = (mesh.cells_x + kBlockCells - 1) / kBlockCells;
    frame.blocks_y = (mesh.cells_y + kBlockCells - 1) / kBlockCells;
    frame.block_low.assign(std::size_t(frame.blocks_x) * frame.blocks_y, kInfinity);
    frame.block_high.assign(frame.block_low.size(), -kInfinity);
    frame.low = kInfinity;
    frame.high = -kInfinity;
    constexpr float kFloatInfinity = std::numeric_limits<float>::infinity();
    frame.cell_range.assign(mesh.offsets.size() - 1, {kFloatInfinity, -kFloatInfinity});
    for (int y = 0; y < mesh.cells_y; ++y) {
      for (int x = 0; x < mesh.cells_x; ++x) {
        const std::size_t c = std::size_t(y) * mesh.cells_x + x;
        const std::size_t b = std::size_t(y / kBlockCells) * frame.blocks_x + x / kBlockCells;
        for (std::uint32_t t = mesh.offsets[c]; t < mesh.offsets[c + 1]; ++t) {
          for (const std::uint32_t l : mesh.triangles[t].layer) {
            const double d = frame.layer_coordinate[l];
            frame.block_low[b] = std::min(frame.block_low[b], d);
            frame.block_high[b] = std::max(frame.block_high[b], d);
            frame.low = std::min(frame.low, d);
            frame.high = std::max(frame.high, d);
            std::array<float, 2>& range = frame.cell_range[c];
            range = {std::min(range[0], float(d)), std::max(range[1], float(d))};
          }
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

void SpiralRenderer::March(int index, const Vec3& o, const Vec3& r, Hit* hit) const {
  const TextureFrame& frame = frames_[index];
  const LayeredDepthImage& ldi = object_.textures[index].ldi;
  const LdiSurface& mesh = frame.surface;
  if (frame.low > frame.high) return;
  // The ray as a line over the cells between pixel centres, X = x0 + s dx cells across (cell x
  // spans the centres of pixels x and x + 1), Y likewise, depth coordinate d0 + s dd, over a
  // parameter s that grows along the ray; t(s) the ray's own. The ray may run into the texture
  // (towards depth) or, for a texture facing away from the viewer, out of it.
  double x0, dx, y0, dy, d0, dd, s_enter, s_exit;
  double a0 = 0, a1 = 0;  // perspective: h − z = a0 + a1 t, and s = ∓1 / (h − z)
  double sign = 1;
  if (!ldi.centre_local) {
    x0 = o.x() / frame.pitch_x_m - 0.5, dx = r.x() / frame.pitch_x_m;
    y0 = o.y() / frame.pitch_y_m - 0.5, dy = r.y() / frame.pitch_y_m;
    d0 = -o.z() / frame.code_m - 0.5, dd = -r.z() / frame.code_m;
    s_enter = 0;
    s_exit = hit->t;
  } else {
    const Vec3& c = *ldi.centre_local;
    a0 = c.z() - o.z(), a1 = -r.z();
    if (std::abs(a1) <= 1e-9) return;
    // The stretch of the ray below the rectangle's plane and before the hit. Along it the
    // image of the ray is the line through the centre's projections, x = c + h b1 / a1 +
    // h (b0 − b1 a0 / a1)(1 / (h − z)), and −1 / (h − z) grows as the ray goes deeper.
    double t_begin = 0, t_end = hit->t;
    if (a1 > 0) {
      t_begin = std::max(0.0, o.z() / a1);
    } else {
      if (o.z() > 0) return;
      t_end = std::min(t_end, o.z() / a1);
      sign = -1;
    }
    s_enter = -sign / (a0 + a1 * t_begin);
    s_exit = std::isfinite(t_end) ? -sign / (a0 + a1 * t_end) : 0.0;
    x0 = (c.x() + c.z() * r.x() / a1) / frame.pitch_x_m - 0.5;
    dx = -sign * c.z() * ((o.x() - c.x()) - r.x() * a0 / a1) / frame.pitch_x_m;
    y0 = (c.y() + c.z() * r.y() / a1) / frame.pitch_y_m - 0.5;
    dy = -sign * c.z() * ((o.y() - c.y()) - r.y() * a0 / a1) / frame.pitch_y_m;
    d0 = 0, dd = sign;
  }
  const auto ray_t = [&](double s) { return ldi.centre_local ? (-sign / s - a0) / a1 : s; };
  // The box: the cells over the depths the triangles span.
  const double slack = 1e-9 * std::max(1.0, frame.high - frame.low);
  if (!ClipAxis(x0, dx, 0, mesh.cells_x, &s_enter, &s_exit) ||
      !ClipAxis(y0, dy, 0, mesh.cells_y, &s_enter, &s_exit) ||
      !ClipAxis(d0, dd, frame.near, frame.far, &s_enter, &s_exit) ||
      !ClipAxis(d0, dd, frame.low - slack, frame.high + slack, &s_enter, &s_exit))
    return;
  // Whether the depths [low, high] meet the ray's depth coordinates over [s_a, s_b].
  const auto overlaps = [&](double s_a, double s_b, double low, double high) {
    const double da = d0 + s_a * dd, db = d0 + s_b * dd;
    return std::min(da, db) <= high + slack && std::max(da, db) >= low - slack;
  };
  // Blocks whose triangles' codes the ray misses are crossed without reading their cells.
  GridWalk block(x0 / kBlockCells, dx / kBlockCells, y0 / kBlockCells, dy / kBlockCells, s_enter,
                 s_exit, 0, frame.blocks_x - 1, 0, frame.blocks_y - 1);
  constexpr double kEdge = 1e-9;  // cell coordinates: rays along a shared edge meet one side
  do {
    const std::size_t b = std::size_t(block.iy) * frame.blocks_x + block.ix;
    if (frame.block_low[b] > frame.block_high[b] ||
        !overlaps(block.t_a, block.t_b, frame.block_low[b], frame.block_high[b]))
      continue;
    const int x_lo = block.ix * kBlockCells, y_lo = block.iy * kBlockCells;
    GridWalk cell(x0, dx, y0, dy, block.t_a, block.t_b, x_lo,
                  std::min(x_lo + kBlockCells, mesh.cells_x) - 1, y_lo,
                  std::min(y_lo + kBlockCells, mesh.cells_y) - 1);
    do {
      const std::size_t c = std::size_t(cell.iy) * mesh.cells_x + cell.ix;
      const std::uint32_t first = mesh.offsets[c], last = mesh.offsets[c + 1];
      // The cell's range, widened past a float's rounding.
      const double cell_low = frame.cell_range[c][0], cell_high = frame.cell_range[c][1];
      if (first == last || !overlaps(cell.t_a, cell.t_b, cell_low - 1e-6 * std::abs(cell_low),
                                     cell_high + 1e-6 * std::abs(cell_high)))
        continue;
      // In the cell's (u, v) ∈ [0, 1]², the ray is u0 + s dx, v0 + s dy.
      const double u0 = x0 - cell.ix, v0 = y0 - cell.iy;
      double best_s = kInfinity;
      for (std::uint32_t i = first; i < last; ++i) {
        const LdiTriangle& triangle = mesh.triangles[i];
        // The triangle's depth coordinate c + a u + b v against the ray's d0 + s dd.
        const std::array<double, 3>& plane = frame.planes[i];
        // Crossings from either side count: scanned meshes are open and in places wound the
        // other way, and the inside of a skin seen through a hole is surface all the same.
        const double rate = plane[1] * dx + plane[2] * dy - dd;
        if (rate == 0) continue;
        const double s = -(plane[0] + plane[1] * u0 + plane[2] * v0 - d0) / rate;
        if (s < s_enter || s > s_exit || s >= best_s) continue;
        const double u = u0 + s * dx, v = v0 + s * dy;
        if (u < -kEdge || u > 1 + kEdge || v < -kEdge || v > 1 + kEdge) continue;
        const std::array<double, 3> w = TriangleWeights(triangle, u, v);
        if (w[0] < -kEdge || w[1] < -kEdge || w[2] < -kEdge) continue;
        best_s = s;
        const double t = ray_t(s);
        if (t < hit->t) *hit = {t, index, i, u, v};
      }
      if (std::isfinite(best_s)) return;
    } while (cell.Advance());
  } while (block.Advance());
}

void SpiralRenderer::Diffuse(const Hit& hit, float rgb[3]) const {
  const LdiTriangle& triangle = frames_[hit.texture].surface.triangles[hit.triangle];
  const LayeredDepthImage& ldi = object_.textures[hit.texture].ldi;
  const std::array<double, 3> w =
      TriangleWeights(triangle, std::clamp(hit.u, 0.0, 1.0), std::clamp(hit.v, 0.0, 1.0));
  for (int c = 0; c < 3; ++c) {
    double sum = 0;
    for (int k = 0; k < 3; ++k) sum += std::max(0.0, w[k]) * ldi.rgb[3 * triangle.layer[k] + c];
    rgb[c] = float(sum);
  }
}

SpiralRenderer::TextureView SpiralRenderer::ViewOf(int index, const PinholeCamera& camera) const {
  const TextureFrame& frame = frames_[index];
  const int width = camera.width(), height = camera.height();
  TextureView view;
  view.origin = frame.local_from_world * (camera.center() - frame.origin);
  view.local_from_cam = frame.local_from_world * camera.world_from_cam().linear();
  if (frame.low > frame.high) return view;
  const double far_m = frame.deepest_m;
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
    if (cosine >= 0) break;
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
  const int width = camera.width(), height = camera.height();
  *rgb = ImageU8(width, height, 3, 0);
  if (mask) *mask = ImageU8(width, height, 1, 0);
  const int count = int(frames_.size());
  std::vector<TextureView> views;
  for (int i = 0; i < count; ++i) views.push_back(ViewOf(i, camera));
  // The distance to each pixel's hit (+inf: none).
  std::vector<double> hit_t(std::size_t(width) * height, kInfinity);
  // Searches pixel (x, y) in the textures facing the viewer or, `away`, in those facing away from
  // it for a hit nearer than the one it has, and shades the pixel where it finds one.
  const auto search = [&](int x, int y, bool away, std::vector<std::pair<double, int>>* order,
                          std::vector<Vec3>* directions) {
    const Vec3 direction_cam = camera.PixelDirectionCam(x + 0.5, y + 0.5);
    // Textures whose box the ray may enter, the most frontal first.
    order->clear();
    for (int i = 0; i < count; ++i) {
      const TextureView& view = views[i];
      if (x < view.x_lo || x > view.x_hi || y < view.y_lo || y > view.y_hi) continue;
      (*directions)[i] = view.local_from_cam * direction_cam;
      order->push_back({(*directions)[i].z(), i});
    }
    if (order->empty()) return;
    std::sort(order->begin(), order->end());
    // Step 1 (4.2.5): the view-independent component by backward search.
    const std::size_t p = std::size_t(y) * width + x;
    Hit hit{hit_t[p], -1, 0, 0, 0};
    for (const auto& [cosine, i] : *order)
      if ((cosine >= 0) == away) March(i, views[i].origin, (*directions)[i], &hit);
    if (hit.texture < 0) return;
    hit_t[p] = hit.t;
    float colour[3];
    Diffuse(hit, colour);
    if (options.view_dependent) {
      // Step 2: the texture whose rectangle the ray enters sampled the hit from this side.
      const int source = SourceTexture(*order, views, *directions, hit.t);
      ViewDependent(source, views[source].origin + hit.t * (*directions)[source],
                    (*directions)[source], colour);
    }
    std::uint8_t* out = rgb->pixel(x, y);
    for (int c = 0; c < 3; ++c) out[c] = std::uint8_t(std::clamp(std::lround(colour[c]), 0L, 255L));
    if (mask) mask->at(x, y) = 255;
  };
  ParallelFor(0, height, [&](std::int64_t y) {
    std::vector<std::pair<double, int>> order;
    std::vector<Vec3> directions(count);
    for (int x = 0; x < width; ++x) search(x, int(y), false, &order, &directions);
  });
  // Near the outline, and where the hits' distance jumps, the surface can face both the viewer
  // and a texture behind it, which sees it the most frontally: those pixels (beside a pixel with
  // another outcome, or whose neighbour's hit lies more than four pixels' footprint nearer or
  // farther: a surface inclined more than 76° to the view, or a step) search the textures facing
  // away too; and where that finds the object beside background, the background pixels next to
  // it in turn, until the outline stops growing.
  const double jump_per_m = 4 / camera.intrinsics().fx;
  // Only the rows and columns around the hits can be near the outline; they widen by a pixel
  // with every turn.
  int x_min = width, x_max = -1, y_min = height, y_max = -1;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (std::isinf(hit_t[std::size_t(y) * width + x])) continue;
      x_min = std::min(x_min, x), x_max = std::max(x_max, x);
      y_min = std::min(y_min, y), y_max = std::max(y_max, y);
    }
  }
  if (x_max < 0) return;
  const auto widen = [&] {
    x_min = std::max(0, x_min - 1), x_max = std::min(width - 1, x_max + 1);
    y_min = std::max(0, y_min - 1), y_max = std::min(height - 1, y_max + 1);
  };
  widen();
  // Per pixel: 0 not yet, 1 to search the textures facing away, 2 searched; and whether that
  // search found the object where there was none.
  enum : std::uint8_t { kNotYet, kToSearch, kSearched };
  std::vector<std::uint8_t> state(hit_t.size(), kNotYet), grown(hit_t.size(), 0);
  ParallelFor(y_min, y_max + 1, [&](std::int64_t y) {
    for (int x = x_min; x <= x_max; ++x) {
      const double t = hit_t[std::size_t(y) * width + x];
      bool near = false;
      for (int ny = std::max(0, int(y) - 1); ny <= std::min(height - 1, int(y) + 1); ++ny) {
        for (int nx = std::max(0, x - 1); nx <= std::min(width - 1, x + 1); ++nx) {
          const double n = hit_t[std::size_t(ny) * width + nx];
          // inf − inf is NaN and fails the test; inf against a finite distance passes.
          near |= n != t && !(std::abs(n - t) <= jump_per_m * std::min(n, t));
        }
      }
      if (near) state[std::size_t(y) * width + x] = kToSearch;
    }
  });
  for (bool more = true; more;) {
    ParallelFor(y_min, y_max + 1, [&](std::int64_t y) {
      std::vector<std::pair<double, int>> order;
      std::vector<Vec3> directions(count);
      for (int x = x_min; x <= x_max; ++x) {
        const std::size_t p = std::size_t(y) * width + x;
        if (state[p] != kToSearch) continue;
        const bool background = std::isinf(hit_t[p]);
        search(x, int(y), true, &order, &directions);
        state[p] = kSearched;
        grown[p] = background && std::isfinite(hit_t[p]);
      }
    });
    widen();
    more = false;
    for (int y = y_min; y <= y_max; ++y) {
      for (int x = x_min; x <= x_max; ++x) {
        const std::size_t p = std::size_t(y) * width + x;
        if (state[p] != kNotYet) continue;
        for (int ny = std::max(0, y - 1); ny <= std::min(height - 1, y + 1) && !state[p]; ++ny)
          for (int nx = std::max(0, x - 1); nx <= std::min(width - 1, x + 1); ++nx)
            if (grown[std::size_t(ny) * width + nx]) state[p] = kToSearch;
        more |= state[p] == kToSearch;
      }
    }
  }
}

double ObjectPsnr(const ImageU8& image, const ImageU8& truth,
                  const Image<std::int32_t>& object_ids) {
  ImageU8 mask(object_ids.width(), object_ids.height(), 1);
  for (int y = 0; y < mask.height(); ++y)
    for (int x = 0; x < mask.width(); ++x) mask.at(x, y) = object_ids.at(x, y) >= 0 ? 255 : 0;
  return ImagePsnrDb(image, truth, &mask);
}

TruthComparison CompareWithTruth(const ImageU8& rgb, const ImageU8& mask, const ImageU8& truth_rgb,
                                 const Image<std::int32_t>& object_ids) {
  CheckInput(mask.channels() == 1 && mask.width() == object_ids.width() &&
                 mask.height() == object_ids.height(),
             "comparison with the truth: the render's mask ({}x{}x{}) does not match the truth's "
             "{}x{} object ids",
             mask.width(), mask.height(), mask.channels(), object_ids.width(), object_ids.height());
  TruthComparison comparison;
  ImageU8 either(mask.width(), mask.height(), 1, 0);
  int both = 0, any = 0;
  for (int y = 0; y < mask.height(); ++y) {
    for (int x = 0; x < mask.width(); ++x) {
      const bool truth = object_ids.at(x, y) >= 0, render = mask.at(x, y) != 0;
      both += truth && render;
      any += truth || render;
      comparison.render_only_px += render && !truth;
      comparison.truth_only_px += truth && !render;
      either.at(x, y) = truth || render ? 255 : 0;
    }
  }
  comparison.iou = any > 0 ? double(both) / any : 1.0;
  comparison.union_psnr_db = ImagePsnrDb(rgb, truth_rgb, &either);
  comparison.truth_psnr_db = ObjectPsnr(rgb, truth_rgb, object_ids);
  return comparison;
}

}  // namespace rayset::spiral

#include "rayset/render/camera_field_render.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"
#include "rayset/render/color_matching.h"
#include "rayset/render/field_rays.h"

namespace rayset::render {

const char* ToString(FieldMethod method) {
  switch (method) {
    case FieldMethod::kLinear:
      return "linear";
    case FieldMethod::kDrlf:
      return "drlf";
    case FieldMethod::kSweep:
      return "sweep";
    case FieldMethod::kColorMatching:
      return "color";
    case FieldMethod::kDisparitySearch:
      return "disparity";
    case FieldMethod::kCombined:
      return "combined";
  }
  return "?";
}

std::vector<FieldMethod> AllFieldMethods() {
  return {FieldMethod::kLinear,          FieldMethod::kDrlf,
          FieldMethod::kSweep,           FieldMethod::kColorMatching,
          FieldMethod::kDisparitySearch, FieldMethod::kCombined};
}

FieldMethod ParseFieldMethod(const std::string& name) {
  for (FieldMethod method : AllFieldMethods())
    if (name == ToString(method)) return method;
  throw InputError(fmt::format(
      "unknown camera-field method '{}' (linear, drlf, sweep, color, disparity, combined)", name));
}

bool NeedsDisparities(FieldMethod method) {
  return method == FieldMethod::kDisparitySearch || method == FieldMethod::kCombined;
}

void FieldRenderOptions::Check() const {
  disparity.Check();
  sweep.Check();
  drlf.Check();
  CheckInput(std::isfinite(min_disparity_px) && std::isfinite(max_disparity_px),
             "disparity range [{}, {}] must be finite", min_disparity_px, max_disparity_px);
  if (min_disparity_px >= 0 && max_disparity_px >= 0)
    CheckInput(min_disparity_px <= max_disparity_px,
               "disparity range [{}, {}]: the minimum exceeds the maximum", min_disparity_px,
               max_disparity_px);
}

DisparityRange ResolveDisparityRange(const CameraField& field, const FieldRenderOptions& options) {
  DisparityRange range;
  const bool maps = field.has_disparities();
  range.min_px = options.min_disparity_px >= 0 ? options.min_disparity_px
                 : maps                        ? std::max(0.0, field.min_disparity_px() - 1)
                                               : 0.0;
  range.max_px = options.max_disparity_px >= 0 ? options.max_disparity_px
                 : maps                        ? field.max_disparity_px() + 1
                                               : 64.0;
  range.max_px = std::max(range.max_px, range.min_px);
  return range;
}

namespace {

// Linear fallback for rays that neither search resolves: Eq. 6-4 at the vanishing points.
void LinearRay(const FieldRay& ray, float* rgb) {
  double sum[3] = {0, 0, 0}, total = 0;
  for (int i = 0; i < ray.count; ++i) {
    const FieldRayReference& r = ray.refs[i];
    if (r.bz <= 0) continue;
    float color[3];
    r.view->color.SampleBilinear(r.bx / r.bz, r.by / r.bz, color);
    for (int c = 0; c < 3; ++c) sum[c] += r.weight * color[c];
    total += r.weight;
  }
  for (int c = 0; c < 3; ++c) rgb[c] = total > 0 ? float(sum[c] / total) : 0.f;
}

// Copies pixel x of row y of `from` into `to` (x < 0: the whole row).
void KeepPixels(const FieldRendering& from, int y, int x, FieldRendering* to) {
  const int begin = x < 0 ? 0 : x, end = x < 0 ? from.color.width() : x + 1;
  for (int i = begin; i < end; ++i) {
    for (int c = 0; c < 3; ++c) to->color.at(i, y, c) = from.color.at(i, y, c);
    to->holes.at(i, y) = from.holes.at(i, y);
    to->no_data.at(i, y) = from.no_data.at(i, y);
  }
}

// The search methods; with `redraw`, only its non-zero pixels, the others from `previous`.
FieldRendering RenderSearch(const CameraField& field, const PinholeCamera& camera,
                            const FieldRenderOptions& options, const DisparityRange& range,
                            const ImageU8* redraw = nullptr,
                            const FieldRendering* previous = nullptr) {
  const int w = camera.width(), h = camera.height();
  FieldRendering out{ImageF(w, h, 3, 0.f), ImageU8(w, h, 1, 0), ImageU8(w, h, 1, 0)};
  const FieldRayBuilder builder(field, camera);
  ParallelFor(0, h, [&](std::int64_t y) {
    const std::uint8_t* wanted = redraw ? redraw->row(int(y)) : nullptr;
    if (wanted && std::none_of(wanted, wanted + w, [](std::uint8_t v) { return v != 0; })) {
      KeepPixels(*previous, int(y), -1, &out);
      return;
    }
    const FieldRay* rays = builder.Row(int(y));
    float* dst = out.color.row(int(y));
    std::uint8_t* holes = out.holes.row(int(y));
    std::uint8_t* no_data = out.no_data.row(int(y));
    // Per-thread scratch, like the rays.
    thread_local std::vector<std::uint8_t> found;
    if (options.method != FieldMethod::kColorMatching) {
      found.resize(std::size_t(w));
      DisparitySearchRow(rays, w, range, options.disparity, dst, found.data());
    }
    for (int x = 0; x < w; ++x) {
      if (wanted && !wanted[x]) {
        KeepPixels(*previous, int(y), x, &out);
        continue;
      }
      const FieldRay& ray = rays[x];
      float* rgb = dst + 3 * x;
      if (!ray.in_field) {
        no_data[x] = 1;
        continue;
      }
      switch (options.method) {
        case FieldMethod::kColorMatching:
          if (!ColorMatchRay(ray, range, rgb)) LinearRay(ray, rgb);
          break;
        case FieldMethod::kDisparitySearch:
          if (!found[x]) holes[x] = 1;
          break;
        default:
          // 6.3.2: disparity-searching first, colour-matching where it finds nothing.
          if (!found[x] && !ColorMatchRay(ray, range, rgb)) LinearRay(ray, rgb);
          break;
      }
    }
  });
  return out;
}

}  // namespace

FieldRendering RenderCameraField(const CameraField& field, const PinholeCamera& camera,
                                 const FieldRenderOptions& options) {
  options.Check();
  CheckInput(!NeedsDisparities(options.method) || field.has_disparities(),
             "the {} method needs disparity maps: the field's frames name none (compute them "
             "with `rayset mvs FIELD.json -o DIR` and render DIR/transforms.json)",
             ToString(options.method));
  const DisparityRange range = ResolveDisparityRange(field, options);
  const int w = camera.width(), h = camera.height();
  switch (options.method) {
    case FieldMethod::kLinear:
    case FieldMethod::kDrlf: {
      DrlfOptions drlf = options.drlf;
      if (options.method == FieldMethod::kLinear) {
        drlf.focal_depth = std::numeric_limits<double>::infinity();
        drlf.aperture = 1;
      }
      FieldRendering out{ImageF(), ImageU8(w, h, 1, 0), ImageU8()};
      out.color = RenderDrlf(field, camera, drlf, &out.no_data);
      return out;
    }
    case FieldMethod::kSweep: {
      FieldRendering out{ImageF(), ImageU8(w, h, 1, 0), ImageU8()};
      out.color = RenderPlaneSweep(field, camera, range, options.sweep, &out.no_data);
      return out;
    }
    default:
      return RenderSearch(field, camera, options, range);
  }
}

FieldRendering RenderCameraFieldWhere(const CameraField& field, const PinholeCamera& camera,
                                      const FieldRenderOptions& options, const ImageU8& redraw,
                                      const FieldRendering& previous) {
  const int w = camera.width(), h = camera.height();
  CheckInput(redraw.width() == w && redraw.height() == h && previous.color.width() == w &&
                 previous.color.height() == h,
             "a partial re-rendering needs the mask and the previous rendering at the camera's "
             "size {}x{}",
             w, h);
  const bool search = options.method == FieldMethod::kColorMatching ||
                      options.method == FieldMethod::kDisparitySearch ||
                      options.method == FieldMethod::kCombined;
  if (!search) return RenderCameraField(field, camera, options);
  options.Check();
  CheckInput(!NeedsDisparities(options.method) || field.has_disparities(),
             "the {} method needs disparity maps: the field's frames name none",
             ToString(options.method));
  return RenderSearch(field, camera, options, ResolveDisparityRange(field, options), &redraw,
                      &previous);
}

ImageU8 FieldDebugImage(const FieldRendering& rendering) {
  ImageU8 out = U8FromUnit(rendering.color);
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) {
      std::uint8_t* p = out.pixel(x, y);
      if (rendering.holes.at(x, y)) p[0] = 0, p[1] = 255, p[2] = 0;
      if (rendering.no_data.at(x, y)) p[0] = p[1] = p[2] = 0;
    }
  return out;
}

}  // namespace rayset::render

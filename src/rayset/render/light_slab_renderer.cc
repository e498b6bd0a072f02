#include "rayset/render/light_slab_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"

namespace rayset::render {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Rows render in bands: each band is one task of ParallelFor and allocates its parameter
// buffer once.
constexpr int kBandRows = 8;

inline bool InRange(double index, int count) { return index >= -0.5 && index <= count - 0.5; }

// One axis of an interpolation: the two samples around a continuous index and the weight of
// the second, the index clamped to the samples first.
struct Tap {
  int i0, i1;
  float w;
};

inline Tap MakeTap(double index, int count) {
  const double c = std::clamp(index, 0.0, double(count - 1));
  const int i0 = std::min(int(c), std::max(count - 2, 0));
  return {i0, std::min(i0 + 1, count - 1), float(c - i0)};
}

inline int NearestIndex(double index, int count) {
  return std::min(int(std::clamp(index, 0.0, double(count - 1)) + 0.5), count - 1);
}

// A sample's RGB and, in the fourth lane, the next sample's red, which is ignored: one
// unaligned vector load per sample (the colour buffer has one float of padding at its end).
using Rgbx = Eigen::Array4f;
inline Rgbx LoadRgbx(const float* rgb) { return Eigen::Map<const Rgbx>(rgb); }
inline Rgbx Lerp(const Rgbx& a, const Rgbx& b, float w) { return a + w * (b - a); }
inline void StoreRgb(const Rgbx& c, float* out) {
  out[0] = c[0];
  out[1] = c[1];
  out[2] = c[2];
}

// A bilinear lookup on the (s, t) images of the cameras, the same for each camera: the offset
// of the first sample in floats, the offsets to its s and t neighbours, and the weights.
struct StTaps {
  std::int64_t first, ds, dt;
  float ws, wt;
};

inline StTaps MakeStTaps(double si, double ti, int ns, int nt) {
  const Tap s = MakeTap(si, ns), t = MakeTap(ti, nt);
  return {3 * (std::int64_t(t.i0) * ns + s.i0), 3 * std::int64_t(s.i1 - s.i0),
          3 * std::int64_t(t.i1 - t.i0) * ns, s.w, t.w};
}

inline Rgbx BilinearSt(const float* image, const StTaps& st) {
  const float* p = image + st.first;
  const Rgbx top = Lerp(LoadRgbx(p), LoadRgbx(p + st.ds), st.ws);
  const Rgbx bottom = Lerp(LoadRgbx(p + st.dt), LoadRgbx(p + st.dt + st.ds), st.ws);
  return Lerp(top, bottom, st.wt);
}

}  // namespace

const char* ToString(SlabInterpolation interpolation) {
  switch (interpolation) {
    case SlabInterpolation::kNearest:
      return "nearest";
    case SlabInterpolation::kBilinearSt:
      return "bilinear-st";
    case SlabInterpolation::kQuadrilinear:
      return "quadrilinear";
    case SlabInterpolation::kDepthCorrected:
      return "depth";
  }
  return "?";
}

SlabInterpolation ParseSlabInterpolation(const std::string& name) {
  for (SlabInterpolation mode :
       {SlabInterpolation::kNearest, SlabInterpolation::kBilinearSt,
        SlabInterpolation::kQuadrilinear, SlabInterpolation::kDepthCorrected})
    if (name == ToString(mode)) return mode;
  throw InputError("unknown light slab interpolation '" + name +
                   "' (known: nearest, bilinear-st, quadrilinear, depth)");
}

void LightSlabRenderOptions::Check() const {
  CheckInput(depth_iterations >= 0, "depth iterations {} must be >= 0", depth_iterations);
  CheckInput(std::isfinite(visibility_tolerance) && visibility_tolerance >= 0,
             "visibility tolerance {} must be >= 0", visibility_tolerance);
  CheckInput(background_rgb.allFinite(), "the background colour must be finite");
  if (filter) edit::CheckFilterDimension(*filter, 4);
}

LightSlabRenderer::LightSlabRenderer(const raysets::LightSlab& slab,
                                     const AttributeStore& attributes)
    : slab_(slab) {
  const Lattice& lattice = slab.lattice();
  CheckInput(attributes.num_samples() == lattice.size(),
             "light slab: the attributes hold {} samples, the lattice has {}",
             attributes.num_samples(), lattice.size());
  const AttributeChannel& color = attributes.Get(channel::kColor);
  CheckInput(color.components == 3, "light slab: the colour channel has {} components, not 3",
             color.components);

  const auto make_plane = [](const raysets::ParametricPlane& p) {
    const Vec3 a = p.a_axis, b = p.b_axis;
    const double aa = a.dot(a), ab = a.dot(b), bb = b.dot(b), det = aa * bb - ab * ab;
    return Plane{p.origin, p.normal(), (bb * a - ab * b) / det, (aa * b - ab * a) / det};
  };
  uv_ = make_plane(slab.uv_plane());
  st_ = make_plane(slab.st_plane());
  // Heights and focal depths count from the UV plane towards the ST plane.
  if (uv_.normal.dot(st_.origin - uv_.origin) < 0) uv_.normal = -uv_.normal;
  separation_ = std::max(uv_.normal.dot(st_.origin - uv_.origin), 1e-12);
  for (int d = 0; d < 4; ++d)
    axes_[d] = {lattice.axis(d).count, lattice.axis(d).first, 1.0 / lattice.axis(d).step};

  const int nu = axes_[0].count, nv = axes_[1].count, ns = axes_[2].count, nt = axes_[3].count;
  st_pixels_ = std::int64_t(ns) * nt;
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i)
      camera_centers_.push_back(
          slab.uv_plane().At(lattice.axis(0).Value(i), lattice.axis(1).Value(j)));

  colors_.resize(std::size_t(3 * lattice.size() + 1));
  const AttributeChannel* depth =
      attributes.Has(channel::kDepth) ? &attributes.Get(channel::kDepth) : nullptr;
  if (depth) heights_.resize(std::size_t(lattice.size()));
  const std::int64_t camera_stride = std::int64_t(nu) * nv;
  ParallelFor(0, std::int64_t(nu) * nv, [&](std::int64_t camera) {
    const Vec3& center = camera_centers_[camera];
    float* dst = colors_.data() + 3 * camera * st_pixels_;
    for (int t = 0; t < nt; ++t)
      for (int s = 0; s < ns; ++s) {
        // The lattice's own order: u fastest, then v, s, t.
        const std::int64_t sample = camera + camera_stride * (s + std::int64_t(ns) * t);
        const std::int64_t packed = std::int64_t(t) * ns + s;
        std::copy(color.at(sample), color.at(sample) + 3, dst + 3 * packed);
        if (!depth) continue;
        const float d = depth->at(sample)[0];
        const Vec3 ray =
            slab.st_plane().At(lattice.axis(2).Value(s), lattice.axis(3).Value(t)) - center;
        heights_[camera * st_pixels_ + packed] =
            std::isfinite(d) ? float(d / ray.norm() * uv_.normal.dot(ray)) : float(kInf);
      }
  });
}

// For the line C + λ d, d = R d_cam: per plane, λ = n·(O − C) / (n·d) and
// (a, b) = (a*·(C − O) + λ a*·d, b*·(C − O) + λ b*·d), with the world vectors n, a*, b* turned
// into the camera frame once.
class LightSlabRenderer::RayMapper {
 public:
  RayMapper(const PinholeCamera& camera, const Plane& uv, const Plane& st)
      : camera_(camera), uv_(InCamera(camera, uv)), st_(InCamera(camera, st)) {}

  // The (u, v, s, t) of the rays through the pixel centres of row `y`, 4 per pixel, NaN where
  // a ray does not cross the UV plane and then the ST plane.
  void Row(int y, double* params) const {
    const int w = camera_.width();
    const Intrinsics& in = camera_.intrinsics();
    const PlaneInCamera &uv = uv_, &st = st_;
    if (in.has_distortion()) {
      for (int x = 0; x < w; ++x) {
        const Vec3 d = camera_.PixelDirectionCam(x + 0.5, y + 0.5);
        Map(uv.n.dot(d), uv.a.dot(d), uv.b.dot(d), st.n.dot(d), st.a.dot(d), st.b.dot(d),
            params + 4 * x);
      }
      return;
    }
    // Pinhole: d = d0 + x (1/fx, 0, 0) along the row, so each dot product q·d is q·d0 + x q_x/fx.
    const Vec3 d0((0.5 - in.cx) / in.fx, (y + 0.5 - in.cy) / in.fy, 1.0);
    const double dx = 1 / in.fx;
    const double n_uv = uv.n.dot(d0), a_uv = uv.a.dot(d0), b_uv = uv.b.dot(d0);
    const double n_st = st.n.dot(d0), a_st = st.a.dot(d0), b_st = st.b.dot(d0);
    const double n_uv_x = uv.n.x() * dx, a_uv_x = uv.a.x() * dx, b_uv_x = uv.b.x() * dx;
    const double n_st_x = st.n.x() * dx, a_st_x = st.a.x() * dx, b_st_x = st.b.x() * dx;
    for (int x = 0; x < w; ++x)
      Map(n_uv + x * n_uv_x, a_uv + x * a_uv_x, b_uv + x * b_uv_x, n_st + x * n_st_x,
          a_st + x * a_st_x, b_st + x * b_st_x, params + 4 * x);
  }

 private:
  struct PlaneInCamera {
    Vec3 n, a, b;
    double n_offset, a_offset, b_offset;
  };

  static PlaneInCamera InCamera(const PinholeCamera& camera, const Plane& p) {
    const Mat3 cam_from_world_rot = camera.world_from_cam().linear().transpose();
    const Vec3 c = camera.center();
    return PlaneInCamera{cam_from_world_rot * p.normal, cam_from_world_rot * p.a_dual,
                         cam_from_world_rot * p.b_dual, p.normal.dot(p.origin - c),
                         p.a_dual.dot(c - p.origin),    p.b_dual.dot(c - p.origin)};
  }

  // The parameters of one ray from its direction's dot products with each plane's n, a*, b*.
  void Map(double nd_uv, double ad_uv, double bd_uv, double nd_st, double ad_st, double bd_st,
           double* p) const {
    const double lambda_uv = uv_.n_offset / nd_uv, lambda_st = st_.n_offset / nd_st;
    // The line must cross both planes, from UV to ST (the slab's own ray orientation).
    if (!(std::isfinite(lambda_uv) && std::isfinite(lambda_st) && lambda_st > lambda_uv)) {
      p[0] = p[1] = p[2] = p[3] = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    p[0] = uv_.a_offset + lambda_uv * ad_uv;
    p[1] = uv_.b_offset + lambda_uv * bd_uv;
    p[2] = st_.a_offset + lambda_st * ad_st;
    p[3] = st_.b_offset + lambda_st * bd_st;
  }

  const PinholeCamera& camera_;
  PlaneInCamera uv_, st_;
};

template <typename Shade>
BackwardRendering LightSlabRenderer::RenderRows(const PinholeCamera& camera,
                                                const LightSlabRenderOptions& options,
                                                const Shade& shade) const {
  options.Check();
  const int w = camera.width(), h = camera.height();
  const RayMapper mapper(camera, uv_, st_);
  const float background[3] = {float(options.background_rgb[0]), float(options.background_rgb[1]),
                               float(options.background_rgb[2])};

  BackwardRendering result;
  result.color = ImageF(w, h, 3);
  std::vector<std::int64_t> covered(h, 0);
  ParallelFor(0, (h + kBandRows - 1) / kBandRows, [&](std::int64_t band) {
    std::vector<double> params(4 * std::size_t(w));
    for (int y = int(band) * kBandRows; y < std::min(h, int(band + 1) * kBandRows); ++y) {
      mapper.Row(y, params.data());
      if (options.filter) options.filter->Apply(params.data(), w, 4);
      float* out = result.color.row(y);
      for (int x = 0; x < w; ++x) {
        const double* p = params.data() + 4 * x;
        const double ci[4] = {axes_[0].Index(p[0]), axes_[1].Index(p[1]), axes_[2].Index(p[2]),
                              axes_[3].Index(p[3])};
        const bool in_slab = InRange(ci[0], axes_[0].count) && InRange(ci[1], axes_[1].count) &&
                             InRange(ci[2], axes_[2].count) && InRange(ci[3], axes_[3].count);
        if (in_slab && shade(p, ci, out + 3 * x)) {
          ++covered[y];
        } else {
          std::copy(background, background + 3, out + 3 * x);
        }
      }
    }
  });
  for (std::int64_t n : covered) result.covered_pixels += n;
  return result;
}

BackwardRendering LightSlabRenderer::Render(const PinholeCamera& camera,
                                            const LightSlabRenderOptions& options) const {
  const int nu = axes_[0].count, nv = axes_[1].count, ns = axes_[2].count, nt = axes_[3].count;
  switch (options.interpolation) {
    case SlabInterpolation::kNearest:
      return RenderRows(camera, options, [&](const double*, const double* ci, float* out) {
        const int u = NearestIndex(ci[0], nu), v = NearestIndex(ci[1], nv);
        const int s = NearestIndex(ci[2], ns), t = NearestIndex(ci[3], nt);
        StoreRgb(LoadRgbx(CameraColors(u, v) + 3 * (std::int64_t(t) * ns + s)), out);
        return true;
      });
    case SlabInterpolation::kBilinearSt:
      return RenderRows(camera, options, [&](const double*, const double* ci, float* out) {
        StoreRgb(BilinearSt(CameraColors(NearestIndex(ci[0], nu), NearestIndex(ci[1], nv)),
                            MakeStTaps(ci[2], ci[3], ns, nt)),
                 out);
        return true;
      });
    case SlabInterpolation::kQuadrilinear:
      return RenderRows(camera, options, [&](const double*, const double* ci, float* out) {
        const Tap u = MakeTap(ci[0], nu), v = MakeTap(ci[1], nv);
        const StTaps st = MakeStTaps(ci[2], ci[3], ns, nt);
        const Rgbx top = Lerp(BilinearSt(CameraColors(u.i0, v.i0), st),
                              BilinearSt(CameraColors(u.i1, v.i0), st), u.w);
        const Rgbx bottom = Lerp(BilinearSt(CameraColors(u.i0, v.i1), st),
                                 BilinearSt(CameraColors(u.i1, v.i1), st), u.w);
        StoreRgb(Lerp(top, bottom, v.w), out);
        return true;
      });
    case SlabInterpolation::kDepthCorrected:
      break;
  }
  CheckInput(has_depth(), "depth-corrected light slab rendering needs stored depth");
  const double tolerance_h = options.visibility_tolerance * separation_;
  return RenderRows(camera, options, [&](const double* p, const double* ci, float* out) {
    // The wanted ray F(u, v) → G(s, t), and the nearest camera's depth along it (Gortler et
    // al.'s depth correction with the stored depth as the proxy).
    const Vec3 f = slab_.uv_plane().At(p[0], p[1]);
    const Vec3 dir = slab_.st_plane().At(p[2], p[3]) - f;
    const double dir_h = uv_.normal.dot(dir);
    const int ni = NearestIndex(ci[0], nu), nj = NearestIndex(ci[1], nv);
    double h = HeightNearest(ni, nj, ci[2], ci[3]);
    for (int step = 0; step < options.depth_iterations && std::isfinite(h); ++step) {
      const Focus estimate{f + (h / dir_h) * dir, false};
      double si, ti;
      if (!ProjectToCamera(ni, nj, estimate, &si, &ti)) break;
      const double next = HeightNearest(ni, nj, si, ti);
      if (next == h) break;
      h = next;
    }
    const Focus focus = std::isfinite(h) ? Focus{f + (h / dir_h) * dir, false} : Focus{dir, true};
    if (BlendFocused(ci[0], ci[1], focus, 1.0, true, h, tolerance_h, out) > 0) return true;
    return BlendFocused(ci[0], ci[1], focus, 1.0, false, h, tolerance_h, out) > 0;
  });
}

BackwardRendering LightSlabRenderer::RenderDrlf(const PinholeCamera& camera,
                                                const DrlfOptions& drlf,
                                                const LightSlabRenderOptions& options) const {
  drlf.Check();
  return RenderRows(camera, options, [&](const double* p, const double* ci, float* out) {
    const Vec3 f = slab_.uv_plane().At(p[0], p[1]);
    const Vec3 dir = slab_.st_plane().At(p[2], p[3]) - f;
    const Focus focus = std::isfinite(drlf.focal_depth)
                            ? Focus{f + (drlf.focal_depth / uv_.normal.dot(dir)) * dir, false}
                            : Focus{dir, true};
    return BlendFocused(ci[0], ci[1], focus, drlf.aperture, false, kInf, 0, out) > 0;
  });
}

double LightSlabRenderer::BlendFocused(double cu, double cv, const Focus& focus, double aperture,
                                       bool visibility, double focus_h, double tolerance_h,
                                       float* rgb) const {
  const int nu = axes_[0].count, nv = axes_[1].count, ns = axes_[2].count, nt = axes_[3].count;
  const int reach = int(std::ceil(aperture));
  const int i_base = int(std::floor(cu)), j_base = int(std::floor(cv));
  double sum[3] = {0, 0, 0}, total = 0;
  for (int j = std::max(j_base - reach + 1, 0); j <= std::min(j_base + reach, nv - 1); ++j)
    for (int i = std::max(i_base - reach + 1, 0); i <= std::min(i_base + reach, nu - 1); ++i) {
      const double weight = DrlfApertureWeight(i - cu, j - cv, aperture);
      double si, ti;
      if (weight <= 0 || !ProjectToCamera(i, j, focus, &si, &ti)) continue;
      if (!InRange(si, ns) || !InRange(ti, nt)) continue;
      if (visibility) {
        const double stored_h = HeightNearest(i, j, si, ti);
        const bool same = std::isfinite(focus_h) ? std::abs(stored_h - focus_h) <= tolerance_h
                                                 : !std::isfinite(stored_h);
        if (!same) continue;
      }
      const Rgbx c = BilinearSt(CameraColors(i, j), MakeStTaps(si, ti, ns, nt));
      for (int k = 0; k < 3; ++k) sum[k] += weight * c[k];
      total += weight;
    }
  if (total > 0)
    for (int k = 0; k < 3; ++k) rgb[k] = float(sum[k] / total);
  return total;
}

bool LightSlabRenderer::ProjectToCamera(int i, int j, const Focus& focus, double* si,
                                        double* ti) const {
  const Vec3& center = camera_centers_[std::size_t(j) * axes_[0].count + i];
  const Vec3 towards = focus.at_infinity ? focus.point : Vec3(focus.point - center);
  const double denominator = st_.normal.dot(towards);
  const double mu = st_.normal.dot(st_.origin - center) / denominator;
  if (!(std::isfinite(mu) && mu > 0)) return false;
  const Vec3 offset = center + mu * towards - st_.origin;
  *si = axes_[2].Index(st_.a_dual.dot(offset));
  *ti = axes_[3].Index(st_.b_dual.dot(offset));
  return true;
}

float LightSlabRenderer::HeightNearest(int i, int j, double si, double ti) const {
  const int ns = axes_[2].count, nt = axes_[3].count;
  const std::int64_t camera = std::int64_t(j) * axes_[0].count + i;
  return heights_[camera * st_pixels_ + std::int64_t(NearestIndex(ti, nt)) * ns +
                  NearestIndex(si, ns)];
}

}  // namespace rayset::render

#include "rayset/render/concentric_mosaic_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"
#include "rayset/raysets/geometry.h"

namespace rayset::render {
namespace {

LatticeAxis CentredAxis(const char* name, int n, double size) {
  return {name, n, -0.5 * size + 0.5 * size / n, size / n, false};
}

}  // namespace

void ConcentricMosaicLayout::Check() const {
  CheckInput(center.allFinite(), "concentric mosaic layout: the centre must be finite");
  CheckInput(std::isfinite(radius_m) && radius_m > 0,
             "concentric mosaic layout: radius {} m must be > 0", radius_m);
  CheckInput(radial_samples >= 1 && angular_samples >= 1 && vertical_samples >= 1,
             "concentric mosaic layout: {} radial, {} angular and {} vertical samples, need >= 1 "
             "each",
             radial_samples, angular_samples, vertical_samples);
  CheckInput(vertical_fov_deg > 0 && vertical_fov_deg < 180,
             "concentric mosaic layout: vertical field of view {}° must be in (0, 180)",
             vertical_fov_deg);
}

raysets::ConcentricMosaic MakeConcentricMosaic(const ConcentricMosaicLayout& layout) {
  layout.Check();
  // v in pixels of the slit: f = (n_v / 2) / tan(fov / 2).
  const double focal = 0.5 * layout.vertical_samples /
                       std::tan(0.5 * layout.vertical_fov_deg * std::numbers::pi / 180);
  const double step_alpha = 2 * std::numbers::pi / layout.angular_samples;
  const double r2 = layout.radius_m * layout.radius_m;
  const LatticeAxis radial = layout.radial_samples == 1
                                 ? LatticeAxis{"r2", 1, 0, r2, false}
                                 : LatticeAxis{"r2", layout.radial_samples, -r2,
                                               2 * r2 / (layout.radial_samples - 1), false};
  return raysets::ConcentricMosaic(
      layout.center, focal,
      Lattice({radial,
               {"alpha", layout.angular_samples, 0, step_alpha, true},
               CentredAxis("v", layout.vertical_samples, layout.vertical_samples)}),
      raysets::RadialSpacing::kSquareRoot);
}

void MosaicRenderOptions::Check() const {
  CheckInput(assumed_depth_m > 0 && !std::isnan(assumed_depth_m), "assumed depth {} m must be > 0",
             assumed_depth_m);
  CheckInput(background_rgb.allFinite(), "the background colour must be finite");
  if (filter) edit::CheckFilterDimension(*filter, 3);
}

ConcentricMosaicRenderer::ConcentricMosaicRenderer(const raysets::ConcentricMosaic& mosaic,
                                                   const AttributeStore& attributes)
    : mosaic_(mosaic) {
  const Lattice& lattice = mosaic.lattice();
  CheckInput(attributes.num_samples() == lattice.size(),
             "concentric mosaic: the attributes hold {} samples, the lattice has {}",
             attributes.num_samples(), lattice.size());
  const AttributeChannel& color = attributes.Get(channel::kColor);
  CheckInput(color.components == 3,
             "concentric mosaic: the colour channel has {} components, not 3", color.components);
  const int nr = lattice.axis(0).count, na = lattice.axis(1).count, nv = lattice.axis(2).count;
  colors_.resize(std::size_t(3 * lattice.size()));
  ParallelFor(0, na, [&](std::int64_t a) {
    for (int r = 0; r < nr; ++r)
      for (int v = 0; v < nv; ++v) {
        // The lattice's own order: r fastest, then α, then v.
        const std::int64_t sample = r + nr * (a + std::int64_t(na) * v);
        const std::int64_t packed = (a * nr + r) * nv + v;
        std::copy(color.at(sample), color.at(sample) + 3, colors_.data() + 3 * packed);
      }
  });
}

void ConcentricMosaicRenderer::RowParams(const PinholeCamera& camera, int y,
                                         const MosaicRenderOptions& options, double* params) const {
  const LatticeAxis& a_axis = mosaic_.lattice().axis(1);
  const Vec3 o = mosaic_.center(), p = camera.center();
  const double f = mosaic_.focal();
  const int w = camera.width();
  for (int x = 0; x < w; ++x) {
    const Vec3 d = camera.world_from_cam().linear() * camera.PixelDirectionCam(x + 0.5, y + 0.5);
    const double horizontal = std::hypot(d.x(), d.y());
    double* u = params + 3 * x;
    if (horizontal <= 1e-12) {
      u[0] = u[1] = u[2] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    // The column: the ray's vertical plane is tangent to the circle of signed radius r at
    // angle α = θ − π/2 (Eq. 3-11 reversed).
    const double alpha = raysets::WrapAngleToAxis(Theta(d) - std::numbers::pi / 2, a_axis);
    const Vec2 radial(std::cos(alpha), std::sin(alpha));
    const double r = (p.x() - o.x()) * radial.x() + (p.y() - o.y()) * radial.y();
    // The row: the same elevation, or the mosaic ray from the tangent point C that meets the
    // wanted ray at the assumed depth D. Along the tangent, P sits t_P from C, so the point
    // D further on is t_P + D from C and D tan φ + (P_z − O_z) above C.
    const double tan_phi = d.z() / horizontal;
    double tan_mosaic = tan_phi;
    if (std::isfinite(options.assumed_depth_m)) {
      const double t_p = -(p.x() - o.x()) * radial.y() + (p.y() - o.y()) * radial.x();
      const double depth = options.assumed_depth_m;
      tan_mosaic = (depth * tan_phi + p.z() - o.z()) / (t_p + depth);
    }
    u[0] = mosaic_.RadialOf(r);
    u[1] = alpha;
    u[2] = f * tan_mosaic;
  }
  if (options.filter) options.filter->Apply(params, w, 3);
}

bool ConcentricMosaicRenderer::Sample(const double* u, bool nearest, float* rgb) const {
  const Lattice& lattice = mosaic_.lattice();
  const LatticeAxis &r_axis = lattice.axis(0), &a_axis = lattice.axis(1), &v_axis = lattice.axis(2);
  const int nr = r_axis.count, na = a_axis.count, nv = v_axis.count;
  if (!std::isfinite(u[1])) return false;
  const double ri = r_axis.Index(u[0]), ai = a_axis.Index(u[1]), vi = v_axis.Index(u[2]);
  if (!(ri >= -0.5 && ri <= nr - 0.5 && vi >= -0.5 && vi <= nv - 0.5)) return false;
  const auto slit = [&](int a, int r_index) {
    return colors_.data() + 3 * (std::int64_t(a) * nr + r_index) * nv;
  };
  if (nearest) {
    const int rn = std::min(int(std::clamp(ri, 0.0, nr - 1.0) + 0.5), nr - 1);
    const int an = int(std::lround(ai)) % na;
    const int vn = std::min(int(std::clamp(vi, 0.0, nv - 1.0) + 0.5), nv - 1);
    std::copy(slit(an, rn) + 3 * vn, slit(an, rn) + 3 * vn + 3, rgb);
    return true;
  }
  // Trilinear: r and v clamped to the samples, α periodic.
  const double rc = std::clamp(ri, 0.0, nr - 1.0), vc = std::clamp(vi, 0.0, nv - 1.0);
  const int r0 = std::min(int(rc), std::max(nr - 2, 0)), r1 = std::min(r0 + 1, nr - 1);
  const int v0 = std::min(int(vc), std::max(nv - 2, 0)), v1 = std::min(v0 + 1, nv - 1);
  const int a0 = int(std::floor(ai)) % na, a1 = (a0 + 1) % na;
  const float wr = float(rc - r0), wv = float(vc - v0), wa = float(ai - std::floor(ai));
  for (int k = 0; k < 3; ++k) {
    float value = 0;
    for (int corner = 0; corner < 4; ++corner) {
      const int a = corner & 1 ? a1 : a0, rr = corner & 2 ? r1 : r0;
      const float* s = slit(a, rr);
      const float along_v = s[3 * v0 + k] + wv * (s[3 * v1 + k] - s[3 * v0 + k]);
      value += (corner & 1 ? wa : 1 - wa) * (corner & 2 ? wr : 1 - wr) * along_v;
    }
    rgb[k] = value;
  }
  return true;
}

BackwardRendering ConcentricMosaicRenderer::Render(const PinholeCamera& camera,
                                                   const MosaicRenderOptions& options) const {
  options.Check();
  const float background[3] = {float(options.background_rgb[0]), float(options.background_rgb[1]),
                               float(options.background_rgb[2])};
  const int w = camera.width(), h = camera.height();
  BackwardRendering result;
  result.color = ImageF(w, h, 3);
  std::vector<std::int64_t> covered(h, 0);
  ParallelFor(0, h, [&](std::int64_t row) {
    const int y = int(row);
    std::vector<double> params(3 * std::size_t(w));
    RowParams(camera, y, options, params.data());
    float* out = result.color.row(y);
    for (int x = 0; x < w; ++x) {
      float* dst = out + 3 * x;
      if (Sample(params.data() + 3 * x, options.nearest, dst))
        ++covered[y];
      else
        std::copy(background, background + 3, dst);
    }
  });
  for (std::int64_t n : covered) result.covered_pixels += n;
  return result;
}

}  // namespace rayset::render

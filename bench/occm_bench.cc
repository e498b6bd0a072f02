// OCCM rendering (4.1.3) at the thesis's Happy Buddha sampling: 175 mosaics × 540 angles × 336
// rows, 8-bit depth. The object is analytic (two spheres with a surface pattern, sampled in
// closed form), so the benchmark measures the renderer alone. The views are 640×480 with the
// object filling the frame, from three distances and heights, on all threads (2 on the build
// machine): BM_OccmRender/640x480/<view>.
#include <cmath>

#include <benchmark/benchmark.h>

#include "rayset/core/parallel.h"
#include "rayset/render/occm_renderer.h"

namespace rayset {
namespace {

// Distance to the first of the two spheres along `ray` (+inf: none) and the colour there.
double TraceSpheres(const Ray& ray, Vec3* color) {
  const Vec3 centers[2] = {Vec3(0.05, 0, 0.2), Vec3(0.3, 0.3, -0.55)};
  const double radii[2] = {0.5, 0.3};
  double best = INFINITY;
  for (int s = 0; s < 2; ++s) {
    const Vec3 w = ray.origin - centers[s];
    const double b = w.dot(ray.direction), c = w.squaredNorm() - radii[s] * radii[s];
    if (b * b - c < 0) continue;
    const double t = -b - std::sqrt(b * b - c);
    if (t > 0 && t < best) best = t;
  }
  if (std::isfinite(best)) {
    const Vec3 p = ray.At(best);
    *color = Vec3(0.5 + 0.4 * std::sin(9 * p.x()), 0.5 + 0.4 * std::sin(8 * p.y()),
                  0.5 + 0.4 * std::sin(11 * p.z()));
  }
  return best;
}

const raysets::Occm& BuddhaSizedOccm() {
  static const raysets::Occm occm = [] {
    raysets::OccmCylinder cylinder;
    cylinder.radius_m = 0.55;
    cylinder.height_m = 2.11;  // 2R / H = 175 / 336
    const raysets::OccmRayset rayset(cylinder, {175, 540, 336});
    raysets::Occm result(rayset, 8);
    const raysets::OccmSize& size = rayset.size();
    ParallelFor(0, size.angles, [&](std::int64_t j) {
      Params u(3);
      u[1] = rayset.Angle(int(j));
      for (int i = 0; i < size.mosaics; ++i) {
        u[0] = rayset.Radius(i);
        for (int k = 0; k < size.rows; ++k) {
          u[2] = rayset.Height(k);
          Vec3 color;
          const double depth = TraceSpheres(rayset.Support(u), &color);
          const std::uint16_t code = raysets::QuantizeDepth(depth, rayset.ChordLength(u[0]), 8);
          result.set_depth_code(i, int(j), k, code);
          if (code == 0) continue;
          for (int ch = 0; ch < 3; ++ch)
            result.color_column(i, int(j))[3 * k + ch] =
                raysets::LinearToSrgbCode(float(color[ch]));
        }
      }
    });
    return result;
  }();
  return occm;
}

// A 640×480 camera at `distance` from the axis and `height` above mid-height, looking at the
// axis 0.1 m below its own height, with the cylinder's height filling the frame.
PinholeCamera View(double distance, double height) {
  Intrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = k.fy = 480 * (distance - 0.55) / 2.11;
  k.cx = 320;
  k.cy = 240;
  const Vec3 center(distance * std::cos(0.7), distance * std::sin(0.7), height);
  return PinholeCamera(k, LookAt(center, Vec3(0, 0, height - 0.1), Vec3::UnitZ()));
}

void BM_OccmRender(benchmark::State& state, double distance, double height) {
  const raysets::Occm& occm = BuddhaSizedOccm();
  render::OccmRenderer renderer(occm);
  const PinholeCamera camera = View(distance, height);
  render::OccmView view;
  renderer.Render(camera, &view);
  for (auto _ : state) {
    renderer.Render(camera, &view);
    benchmark::DoNotOptimize(view.color.row(0));
  }
  state.counters["threads"] = NumThreads();
}

BENCHMARK_CAPTURE(BM_OccmRender, 640x480 / far_telephoto, 8.0, 0.3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_OccmRender, 640x480 / middle, 2.5, -0.4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_OccmRender, 640x480 / close_wide, 1.2, 0.6)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace rayset

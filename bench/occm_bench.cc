// OCCM rendering (4.1.3) at the thesis's Happy Buddha sampling: 175 mosaics × 540 angles × 336
// rows, 8-bit depth, against its peer, ray tracing the same view with the scene module. The
// object is two spheres: the OCCM samples them in closed form with a colour pattern, the peer
// traces them as a scene (Embree, a noise-textured Blinn-Phong material, one light, no shadows:
// one ray a pixel). The views are 640×480 with the object filling the
// frame, from three distances and heights, on 1 and 2 threads:
//   BM_OccmRender/<view>/threads:<n>    the OCCM renderer alone;
//   BM_RayTraceView/<view>/threads:<n>  scene::RenderPinhole of the same camera.
// Both report medians of 5 repetitions; BM_RayTraceView's "over_occm" counter is the ratio of
// its median frame time to the OCCM's for the same view and threads in the same run.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include "rayset/core/parallel.h"
#include "rayset/render/occm_renderer.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/scene.h"

namespace rayset {
namespace {

constexpr double kRadius = 0.55, kHeight = 2.11;  // 2R / H = 175 / 336
const std::pair<Vec3, double> kSpheres[2] = {{Vec3(0.05, 0, 0.2), 0.5},
                                             {Vec3(0.3, 0.3, -0.55), 0.3}};

const scene::Scene& Spheres() {
  static const scene::Scene scene = [] {
    scene::Scene result;
    scene::Material material;
    material.diffuse = scene::Texture::Noise(Vec3(0.25, 0.3, 0.2), Vec3(0.85, 0.8, 0.7), 0.05, 3);
    material.specular = Vec3::Constant(0.1);
    material.shininess = 30;
    for (const auto& [center, radius] : kSpheres) result.AddSphere({center, radius}, material, "");
    result.AddLight(scene::Light::Directional(Vec3(0.4, 0.6, -1), Vec3::Constant(2.4)));
    result.SetAmbient(Vec3::Constant(0.15));
    result.Commit();
    return result;
  }();
  return scene;
}

const scene::ShadingOptions& Shading() {
  static const scene::ShadingOptions shading = [] {
    scene::ShadingOptions options;
    options.shadows = false;
    return options;
  }();
  return shading;
}

// Distance to the first of the two spheres along `ray` (+inf: none) and a colour pattern there:
// the OCCM is sampled in closed form (fast enough under callgrind).
double TraceSpheres(const Ray& ray, Vec3* color) {
  double best = INFINITY;
  for (const auto& [center, radius] : kSpheres) {
    const Vec3 w = ray.origin - center;
    const double b = w.dot(ray.direction), c = w.squaredNorm() - radius * radius;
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
    cylinder.radius_m = kRadius;
    cylinder.height_m = kHeight;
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
          const float rgb[3] = {float(color[0]), float(color[1]), float(color[2])};
          result.set_sample(i, int(j), k, rgb, depth);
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
  k.fx = k.fy = 480 * (distance - kRadius) / kHeight;
  k.cx = 320;
  k.cy = 240;
  const Vec3 center(distance * std::cos(0.7), distance * std::sin(0.7), height);
  return PinholeCamera(k, LookAt(center, Vec3(0, 0, height - 0.1), Vec3::UnitZ()));
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// Seconds per iteration of each loop, timed one iteration at a time.
template <typename F>
std::vector<double> TimedLoop(benchmark::State& state, const F& run) {
  std::vector<double> seconds;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    run();
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return seconds;
}

// The OCCM medians of this run, by view and thread count, for the peer's ratio.
std::map<std::pair<std::string, int>, double>& OccmMedians() {
  static std::map<std::pair<std::string, int>, double> medians;
  return medians;
}

void BM_OccmRender(benchmark::State& state, const char* view_name, double distance, double height) {
  SetNumThreads(int(state.range(0)));
  const raysets::Occm& occm = BuddhaSizedOccm();
  render::OccmRenderer renderer(occm);
  const PinholeCamera camera = View(distance, height);
  render::OccmView view;
  renderer.Render(camera, &view);
  const double median = Median(TimedLoop(state, [&] {
    renderer.Render(camera, &view);
    benchmark::DoNotOptimize(view.color.row(0));
  }));
  OccmMedians()[{view_name, int(state.range(0))}] = median;
  state.counters["threads"] = NumThreads();
}

// The peer; "over_occm" is its median over BM_OccmRender's for the same view and threads
// (measured earlier in the same run; 0 when that was filtered out).
void BM_RayTraceView(benchmark::State& state, const char* view_name, double distance,
                     double height) {
  SetNumThreads(int(state.range(0)));
  const PinholeCamera camera = View(distance, height);
  const double median = Median(TimedLoop(state, [&] {
    benchmark::DoNotOptimize(scene::RenderPinhole(Spheres(), camera, Shading()).color);
  }));
  const auto occm = OccmMedians().find({view_name, int(state.range(0))});
  state.counters["over_occm"] = occm == OccmMedians().end() ? 0 : median / occm->second;
  state.counters["threads"] = NumThreads();
}

#define RAYSET_OCCM_VIEW(function, name, distance, height)   \
  BENCHMARK_CAPTURE(function, name, #name, distance, height) \
      ->ArgName("threads")                                   \
      ->Arg(1)                                               \
      ->Arg(2)                                               \
      ->Repetitions(5)                                       \
      ->ReportAggregatesOnly(true)                           \
      ->Unit(benchmark::kMillisecond)                        \
      ->UseRealTime()

RAYSET_OCCM_VIEW(BM_OccmRender, far_telephoto, 8.0, 0.3);
RAYSET_OCCM_VIEW(BM_OccmRender, middle, 2.5, -0.4);
RAYSET_OCCM_VIEW(BM_OccmRender, close_wide, 1.2, 0.6);
RAYSET_OCCM_VIEW(BM_RayTraceView, far_telephoto, 8.0, 0.3);
RAYSET_OCCM_VIEW(BM_RayTraceView, middle, 2.5, -0.4);
RAYSET_OCCM_VIEW(BM_RayTraceView, close_wide, 1.2, 0.6);

}  // namespace
}  // namespace rayset

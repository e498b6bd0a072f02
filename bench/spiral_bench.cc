// Spiral texture rendering (4.2.5) of a 640 × 480 view: BM_SpiralRenderViewIndependent (the
// first step alone) and BM_SpiralRenderFull (both steps), /threads:1 and /threads:2; the bunny
// built at k = 1/24 from 100 ray-traced photos, box faces at 128 px/m. The peer, measured in the
// same run: BM_RayTraceSameView, the scene module ray tracing the same view of the mesh the
// textures were built from (Embree, shading with shadows). Prints the ratio of each spiral render
// to the ray tracer at the same thread count (medians with --benchmark_repetitions).
#include <cstdio>
#include <map>
#include <string>

#include <benchmark/benchmark.h>

#include "rayset/core/parallel.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/default_scene.h"
#include "rayset/spiral/shiny_object.h"
#include "rayset/spiral/spiral_build.h"
#include "rayset/spiral/spiral_render.h"

namespace {

using namespace rayset;

const scene::Scene& BunnyScene() {
  static const scene::Scene scene = spiral::MakeMeshObjectScene(scene::kOpenCvDocBunnyPath);
  return scene;
}

const spiral::SpiralObject& Bunny() {
  static const spiral::SpiralObject object = [] {
    const scene::Scene& scene = BunnyScene();
    spiral::PhotoRigOptions rig;
    rig.count = 100;
    const std::vector<spiral::Photo> photos = spiral::RenderPhotosAround(scene, rig);
    spiral::BuildOptions options;
    options.k = 1.0 / 24;
    return spiral::BuildSpiralObject(scene, spiral::BoxSupportRects(scene.bounds(), 0.02, 128),
                                     photos, options);
  }();
  return object;
}

PinholeCamera View() {
  Intrinsics intrinsics;
  intrinsics.width = 640;
  intrinsics.height = 480;
  intrinsics.fx = intrinsics.fy = 600;
  intrinsics.cx = 320;
  intrinsics.cy = 240;
  return PinholeCamera(intrinsics, LookAt(Vec3(1.3, -2.2, 1.4), Vec3(0, 0, 0.5), Vec3::UnitZ()));
}

void RenderBunny(benchmark::State& state, bool view_dependent) {
  const spiral::SpiralRenderer renderer(Bunny());
  SetNumThreads(int(state.range(0)));
  const PinholeCamera camera = View();
  spiral::SpiralRenderOptions options;
  options.view_dependent = view_dependent;
  ImageU8 rgb;
  for (auto _ : state) {
    renderer.Render(camera, options, &rgb);
    benchmark::DoNotOptimize(rgb.row(0));
  }
}

void BM_SpiralRenderViewIndependent(benchmark::State& state) { RenderBunny(state, false); }
void BM_SpiralRenderFull(benchmark::State& state) { RenderBunny(state, true); }

void BM_RayTraceSameView(benchmark::State& state) {
  const scene::Scene& scene = BunnyScene();
  SetNumThreads(int(state.range(0)));
  const PinholeCamera camera = View();
  for (auto _ : state) {
    const scene::RenderedView view = scene::RenderPinhole(scene, camera, {});
    benchmark::DoNotOptimize(view.color.row(0));
  }
}

BENCHMARK(BM_SpiralRenderViewIndependent)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_SpiralRenderFull)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RayTraceSameView)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Keeps the real time of every benchmark (the median when repeated) to print the ratios.
class SpiralRatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.aggregate_name == "median" ||
          (run.run_type == Run::RT_Iteration && run.repetitions <= 1))
        real_ms_[run.run_name.str()] = run.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void PrintRatios() const {
    for (const char* threads : {"threads:1", "threads:2"}) {
      const auto peer = real_ms_.find(std::string("BM_RayTraceSameView/") + threads + "/real_time");
      if (peer == real_ms_.end()) continue;
      for (const char* name : {"BM_SpiralRenderViewIndependent", "BM_SpiralRenderFull"}) {
        const auto own = real_ms_.find(std::string(name) + "/" + threads + "/real_time");
        if (own == real_ms_.end()) continue;
        std::printf("%s/%s: %.2f ms, %.2fx the ray tracer's %.2f ms\n", name, threads, own->second,
                    own->second / peer->second, peer->second);
      }
    }
  }

 private:
  std::map<std::string, double> real_ms_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  SpiralRatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatios();
  benchmark::Shutdown();
  return 0;
}

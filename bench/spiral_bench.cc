// Spiral texture rendering (4.2.5) of a 640 × 480 view: BM_SpiralRenderViewIndependent (the
// first step alone) and BM_SpiralRenderFull (both steps), /threads:1 and /threads:2; the bunny
// built at k = 1/24 from 100 ray-traced photos, box faces at 128 px/m. With one thread the CPU
// time is the whole work of a frame.
#include <benchmark/benchmark.h>

#include "rayset/core/parallel.h"
#include "rayset/render/spiral/spiral_build.h"
#include "rayset/render/spiral/spiral_render.h"

namespace {

using namespace rayset;

const spiral::SpiralObject& Bunny() {
  static const spiral::SpiralObject object = [] {
    const scene::Scene scene =
        spiral::MakeShinyObjectScene("/usr/share/doc/opencv-doc/examples/viz/data/bunny.ply");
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

void RenderBunny(benchmark::State& state, bool view_dependent) {
  SetNumThreads(int(state.range(0)));
  const spiral::SpiralRenderer renderer(Bunny());
  Intrinsics intrinsics;
  intrinsics.width = 640;
  intrinsics.height = 480;
  intrinsics.fx = intrinsics.fy = 600;
  intrinsics.cx = 320;
  intrinsics.cy = 240;
  const PinholeCamera camera(intrinsics,
                             LookAt(Vec3(1.3, -2.2, 1.4), Vec3(0, 0, 0.5), Vec3::UnitZ()));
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

}  // namespace

BENCHMARK_MAIN();

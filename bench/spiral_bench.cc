// Spiral texture rendering (4.2.5) at 640 × 480: BM_SpiralRender/640x480/<vi|full>/<threads>,
// the bunny built at k = 1/24 from 100 ray-traced photos, box faces at 128 px/m. With one thread
// the CPU time is the whole work of a frame.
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

void BM_SpiralRender(benchmark::State& state, bool view_dependent) {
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
BENCHMARK_CAPTURE(BM_SpiralRender, 640x480 / vi, false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_SpiralRender, 640x480 / full, true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

// Backward light slab rendering (3.3.1): a 640×480 camera from a 32×32×256×256 slab.
#include <cmath>
#include <memory>

#include <benchmark/benchmark.h>

#include "rayset/core/parallel.h"
#include "rayset/edit/light_slab_filters.h"
#include "rayset/render/light_slab_layout.h"
#include "rayset/render/light_slab_renderer.h"

namespace rayset {
namespace {

struct SlabFixture {
  LightSlabLayout layout;
  std::unique_ptr<raysets::LightSlab> slab;
  std::unique_ptr<LightSlabRenderer> renderer;
  PinholeCamera camera;

  SlabFixture() {
    layout.uv_samples = 32;
    layout.st_samples = 256;
    layout.uv_size_m = 0.5;
    layout.st_size_m = 3;
    slab = std::make_unique<raysets::LightSlab>(MakeLightSlab(layout));
    const Lattice& lattice = slab->lattice();
    // Procedural attributes (the cost of a lookup does not depend on them): a checker on the
    // focal plane, tinted by the camera.
    AttributeStore store(lattice.size());
    AttributeChannel& color = store.Add(channel::kColor, 3);
    AttributeChannel& depth = store.Add(channel::kDepth, 1);
    const std::int64_t cameras = 32 * 32;
    ParallelFor(0, lattice.size() / cameras, [&](std::int64_t st) {
      const int s = int(st % 256), t = int(st / 256);
      for (std::int64_t camera = 0; camera < cameras; ++camera) {
        const std::int64_t i = st * cameras + camera;
        const float checker = ((s / 16 + t / 16) % 2) ? 0.8f : 0.2f;
        color.at(i)[0] = checker;
        color.at(i)[1] = checker * float(camera % 32) / 32;
        color.at(i)[2] = float(camera / 32) / 32;
        depth.at(i)[0] = 4.0f + 0.1f * std::sin(0.1f * s);
      }
    });
    renderer = std::make_unique<LightSlabRenderer>(*slab, store);
    // Between camera samples, so that every interpolation has work to do.
    const PinholeCamera centre = SlabCentreCamera(*slab, 640, 480);
    Isometry3 pose = centre.world_from_cam();
    pose.translation() += Vec3(0.3 * lattice.axis(0).step, 0, 0.6 * lattice.axis(1).step);
    camera = PinholeCamera(centre.intrinsics(), pose);
  }
};

SlabFixture& Fixture() {
  static SlabFixture fixture;
  return fixture;
}

void BM_LightSlabRender(benchmark::State& state, SlabInterpolation interpolation, bool filter) {
  SlabFixture& fixture = Fixture();
  LightSlabRenderOptions options;
  options.interpolation = interpolation;
  if (filter)
    options.filter =
        std::make_shared<edit::RippleFilter>(edit::RippleFilter::Horizontal(0.05, 0.04));
  for (auto _ : state) {
    BackwardRendering image = fixture.renderer->Render(fixture.camera, options);
    benchmark::DoNotOptimize(image.color.row(0));
  }
  state.counters["threads"] = NumThreads();
  state.SetItemsProcessed(state.iterations() * 640 * 480);
}

void BM_LightSlabDrlf(benchmark::State& state) {
  SlabFixture& fixture = Fixture();
  DrlfOptions drlf;
  drlf.focal_depth = 4;
  drlf.aperture = 2;
  for (auto _ : state) {
    BackwardRendering image = fixture.renderer->RenderDrlf(fixture.camera, drlf, {});
    benchmark::DoNotOptimize(image.color.row(0));
  }
  state.SetItemsProcessed(state.iterations() * 640 * 480);
}

BENCHMARK_CAPTURE(BM_LightSlabRender, 640x480_32x32x256x256_nearest, SlabInterpolation::kNearest,
                  false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_LightSlabRender, 640x480_32x32x256x256_bilinear_st,
                  SlabInterpolation::kBilinearSt, false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_LightSlabRender, 640x480_32x32x256x256_quadrilinear,
                  SlabInterpolation::kQuadrilinear, false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_LightSlabRender, 640x480_32x32x256x256_quadrilinear_ripple_h,
                  SlabInterpolation::kQuadrilinear, true)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_LightSlabRender, 640x480_32x32x256x256_depth,
                  SlabInterpolation::kDepthCorrected, false)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_LightSlabDrlf)
    ->Name("BM_LightSlabDrlf/640x480_32x32x256x256_aperture2")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace rayset

BENCHMARK_MAIN();

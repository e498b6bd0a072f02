// Backward light slab rendering (3.3.1): a 640×480 camera from a 32×32×256×256 slab, per
// interpolation, on /threads:1 and /threads:2. The peer, BM_LightSlabReference, renders the
// quadrilinear image the straightforward way (per pixel: the camera's ray, the slab's reverse
// mapping, 16 samples read from the attribute store in lattice order); the ratio against it
// is printed at the end. CPU time is the process's, all threads together.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "rayset/core/parallel.h"
#include "rayset/edit/light_slab_filters.h"
#include "rayset/render/light_slab_layout.h"
#include "rayset/render/light_slab_renderer.h"

namespace rayset {
namespace {

struct SlabFixture {
  render::LightSlabLayout layout;
  std::unique_ptr<raysets::LightSlab> slab;
  AttributeStore store;
  std::unique_ptr<render::LightSlabRenderer> renderer;
  PinholeCamera camera;

  SlabFixture() {
    layout.uv_samples = 32;
    layout.st_samples = 256;
    layout.uv_size_m = 0.5;
    layout.st_size_m = 3;
    slab = std::make_unique<raysets::LightSlab>(render::MakeLightSlab(layout));
    const Lattice& lattice = slab->lattice();
    // Procedural attributes (the cost of a lookup does not depend on them): a checker on the
    // focal plane, tinted by the camera.
    store = AttributeStore(lattice.size());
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
    renderer = std::make_unique<render::LightSlabRenderer>(*slab, store);
    // Between camera samples, so that every interpolation has work to do.
    const PinholeCamera centre = render::SlabCentreCamera(*slab, 640, 480);
    Isometry3 pose = centre.world_from_cam();
    pose.translation() += Vec3(0.3 * lattice.axis(0).step, 0, 0.6 * lattice.axis(1).step);
    camera = PinholeCamera(centre.intrinsics(), pose);
  }
};

SlabFixture& Fixture() {
  static SlabFixture fixture;
  return fixture;
}

// The peer: quadrilinear interpolation written directly from Eq. 3-10's reverse mapping and the
// lattice, one pixel at a time, with the rows in parallel.
ImageF RenderReference(const SlabFixture& fixture) {
  const raysets::LightSlab& slab = *fixture.slab;
  const Lattice& lattice = slab.lattice();
  const AttributeChannel& color = fixture.store.Get(channel::kColor);
  const PinholeCamera& camera = fixture.camera;
  ImageF image(camera.width(), camera.height(), 3);
  ParallelFor(0, camera.height(), [&](std::int64_t y) {
    for (int x = 0; x < camera.width(); ++x) {
      const std::optional<Params> p = slab.Reverse(camera.PixelRay(x + 0.5, y + 0.5));
      if (!p) continue;
      const Params ci = lattice.ContinuousIndex(*p);
      int i0[4];
      double w[4];
      bool inside = true;
      for (int d = 0; d < 4; ++d) {
        const int n = lattice.axis(d).count;
        inside = inside && ci[d] >= -0.5 && ci[d] <= n - 0.5;
        const double c = std::clamp(ci[d], 0.0, double(n - 1));
        i0[d] = std::min(int(c), n - 2);
        w[d] = c - i0[d];
      }
      if (!inside) continue;
      float* out = image.pixel(x, int(y));
      for (int corner = 0; corner < 16; ++corner) {
        double weight = 1;
        std::vector<int> index(4);
        for (int d = 0; d < 4; ++d) {
          const int bit = (corner >> d) & 1;
          index[d] = i0[d] + bit;
          weight *= bit ? w[d] : 1 - w[d];
        }
        const float* c = color.at(lattice.Flatten(index));
        for (int k = 0; k < 3; ++k) out[k] += float(weight * c[k]);
      }
    }
  });
  return image;
}

// Median real and CPU time per benchmark name, for the ratios.
struct Median {
  double real, cpu;
};
std::map<std::string, Median>& Medians() {
  static std::map<std::string, Median> medians;
  return medians;
}

void BM_LightSlabRender(benchmark::State& state, render::SlabInterpolation interpolation,
                        bool filter) {
  SlabFixture& fixture = Fixture();
  SetNumThreads(int(state.range(0)));
  render::LightSlabRenderOptions options;
  options.interpolation = interpolation;
  if (filter)
    options.filter =
        std::make_shared<edit::RippleFilter>(edit::RippleFilter::Horizontal(0.05, 0.04));
  for (auto _ : state) {
    render::BackwardRendering image = fixture.renderer->Render(fixture.camera, options);
    benchmark::DoNotOptimize(image.color.row(0));
  }
  state.SetItemsProcessed(state.iterations() * 640 * 480);
}

void BM_LightSlabDrlf(benchmark::State& state) {
  SlabFixture& fixture = Fixture();
  SetNumThreads(int(state.range(0)));
  render::DrlfOptions drlf;
  drlf.focal_depth = 4;
  drlf.aperture = 2;
  for (auto _ : state) {
    render::BackwardRendering image = fixture.renderer->RenderDrlf(fixture.camera, drlf, {});
    benchmark::DoNotOptimize(image.color.row(0));
  }
  state.SetItemsProcessed(state.iterations() * 640 * 480);
}

void BM_LightSlabReference(benchmark::State& state) {
  SlabFixture& fixture = Fixture();
  SetNumThreads(int(state.range(0)));
  for (auto _ : state) {
    ImageF image = RenderReference(fixture);
    benchmark::DoNotOptimize(image.row(0));
  }
  state.SetItemsProcessed(state.iterations() * 640 * 480);
}

void Register(const std::string& name, const std::function<void(benchmark::State&)>& body) {
  benchmark::RegisterBenchmark(name.c_str(), body)
      ->ArgName("threads")
      ->Arg(1)
      ->Arg(2)
      ->Unit(benchmark::kMillisecond)
      ->MeasureProcessCPUTime()
      ->UseRealTime();
}

// Reports as usual and keeps each median, to print each renderer's ratio against the peer.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs)
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median")
        Medians()[run.run_name.str()] = {run.GetAdjustedRealTime(), run.GetAdjustedCPUTime()};
  }
};

}  // namespace
}  // namespace rayset

int main(int argc, char** argv) {
  using rayset::render::SlabInterpolation;
  const std::string size = "/640x480_32x32x256x256";
  rayset::Register("BM_LightSlabReference" + size + "_quadrilinear", rayset::BM_LightSlabReference);
  for (const auto& [name, mode] : {std::pair{"nearest", SlabInterpolation::kNearest},
                                   std::pair{"bilinear_st", SlabInterpolation::kBilinearSt},
                                   std::pair{"quadrilinear", SlabInterpolation::kQuadrilinear},
                                   std::pair{"depth", SlabInterpolation::kDepthCorrected}})
    rayset::Register(
        "BM_LightSlabRender" + size + "_" + name,
        [mode = mode](benchmark::State& state) { rayset::BM_LightSlabRender(state, mode, false); });
  rayset::Register("BM_LightSlabRender" + size + "_quadrilinear_ripple_h",
                   [](benchmark::State& state) {
                     rayset::BM_LightSlabRender(state, SlabInterpolation::kQuadrilinear, true);
                   });
  rayset::Register("BM_LightSlabDrlf" + size + "_aperture2", rayset::BM_LightSlabDrlf);
  benchmark::Initialize(&argc, argv);
  rayset::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  // The peer's median over each renderer's, same thread count (with --benchmark_repetitions).
  for (const auto& [name, median] : rayset::Medians()) {
    const std::string peer =
        "BM_LightSlabReference" + size + "_quadrilinear" + name.substr(name.find("/threads:"));
    const auto found = rayset::Medians().find(peer);
    if (found == rayset::Medians().end() || found->first == name) continue;
    std::printf("ratio %s: reference / this = %.1f (real), %.1f (CPU)\n", name.c_str(),
                found->second.real / median.real, found->second.cpu / median.cpu);
  }
  benchmark::Shutdown();
  return 0;
}

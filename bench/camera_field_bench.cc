// Camera field rendering (6.3.3): one 640×480 frame from a 4×4 planar field whose neighbour
// disparities span 12.5 to 30 px, rendered at the centre of a grid cell on 2 threads, per
// method (BM_CameraFieldRender/640x480_4x4/<method>); and loading a 16-view 640×480 field with
// its disparity maps from disk (BM_CameraFieldLoad/16x640x480).
#include <filesystem>

#include <benchmark/benchmark.h>

#include "rayset/core/parallel.h"
#include "rayset/render/camera_field_render.h"
#include "rayset/render/synthetic_field.h"

namespace rayset {
namespace {

Intrinsics Vga() {
  Intrinsics k;
  k.width = 640;
  k.height = 480;
  k.fx = k.fy = 480;
  k.cx = 320;
  k.cy = 240;
  return k;
}

// Disparity f·b/z: 480 · 0.3125 / 5 = 30 px for the nearest layer, 12.5 px for the background.
const render::CameraField& Field() {
  static const render::CameraField field = render::MakeSyntheticField(
      render::SyntheticFieldScene::Layers(), render::PlanarGridCameras(4, 4, 0.3125, Vga()), true);
  return field;
}

void BM_CameraFieldRender(benchmark::State& state, render::FieldMethod method) {
  SetNumThreads(2);
  const render::CameraField& field = Field();
  const PinholeCamera camera = field.Rayset().IdealCamera(1.5, 1.5);
  render::FieldRenderOptions options;
  options.method = method;
  for (auto _ : state) benchmark::DoNotOptimize(render::RenderCameraField(field, camera, options));
  state.counters["max_disparity_px"] = field.max_disparity_px();
}
BENCHMARK_CAPTURE(BM_CameraFieldRender, 640x480_4x4 / combined, render::FieldMethod::kCombined)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_CameraFieldRender, 640x480_4x4 / disparity,
                  render::FieldMethod::kDisparitySearch)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_CameraFieldRender, 640x480_4x4 / color, render::FieldMethod::kColorMatching)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_CameraFieldRender, 640x480_4x4 / linear, render::FieldMethod::kLinear)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_CameraFieldLoad(benchmark::State& state) {
  SetNumThreads(2);
  const std::string dir =
      (std::filesystem::temp_directory_path() / "rayset_camera_field_bench").string();
  const std::string path = render::WriteCameraField(Field(), dir);
  for (auto _ : state) benchmark::DoNotOptimize(render::LoadCameraField(path));
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_CameraFieldLoad)
    ->Name("BM_CameraFieldLoad/16x640x480")
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
}  // namespace rayset

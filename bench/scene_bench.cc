// Ray tracing speed of the scene module: BM_PrimaryRays/640x480 is one frame of primary rays
// (intersection, double-precision refinement and Blinn-Phong shading, no shadows) through a
// 100k-triangle mesh on 2 threads; the _Shadows variant adds one occlusion ray per light.
#include <benchmark/benchmark.h>

#include "rayset/core/camera.h"
#include "rayset/core/parallel.h"
#include "rayset/scene/camera_render.h"
#include "rayset/scene/triangle_mesh.h"

namespace rayset::scene {
namespace {

// A displaced sphere of 2 · 250 · 201 − 2 · 201 = 100,098 triangles on a floor, in front of a
// camera that it fills.
const Scene& BenchScene() {
  static const Scene scene = [] {
    Scene s;
    Material clay;
    clay.diffuse = Texture::Noise(Vec3(0.4, 0.35, 0.3), Vec3(0.9, 0.85, 0.8), 0.1, 3);
    clay.specular = Vec3::Constant(0.2);
    s.AddMesh(MakeDisplacedSphere(Vec3(0, 0, 1), 1.0, 250, 201, 0.08), clay, "bumpy sphere");
    Rectangle floor;
    floor.corner = Vec3(-5, -5, 0);
    floor.edge_u = Vec3(10, 0, 0);
    floor.edge_v = Vec3(0, 10, 0);
    Material matte;
    matte.diffuse = Texture::Checker(Vec3::Constant(0.2), Vec3::Constant(0.8), 0.25);
    s.AddRectangle(floor, matte, "floor");
    s.AddLight(Light::Directional(Vec3(0.4, 0.6, -1), Vec3::Constant(2.4)));
    s.AddLight(Light::Point(Vec3(-1.5, -2, 2.5), Vec3::Constant(7)));
    s.SetAmbient(Vec3::Constant(0.1));
    s.Commit();
    return s;
  }();
  return scene;
}

PinholeCamera BenchCamera() {
  Intrinsics intrinsics;
  intrinsics.width = 640;
  intrinsics.height = 480;
  intrinsics.fx = intrinsics.fy = 600;
  intrinsics.cx = 320;
  intrinsics.cy = 240;
  return PinholeCamera(intrinsics, LookAt(Vec3(0, -3.2, 1.2), Vec3(0, 0, 0.9), Vec3::UnitZ()));
}

void RenderFrames(benchmark::State& state, bool shadows) {
  const Scene& scene = BenchScene();
  const PinholeCamera camera = BenchCamera();
  ShadingOptions shading;
  shading.shadows = shadows;
  SetNumThreads(2);
  for (auto _ : state) {
    RenderedView view = RenderPinhole(scene, camera, shading);
    benchmark::DoNotOptimize(view.color.row(0));
  }
  state.counters["Mrays/s"] = benchmark::Counter(double(camera.width()) * camera.height() * 1e-6,
                                                 benchmark::Counter::kIsIterationInvariantRate);
  SetNumThreads(0);
}

void BM_PrimaryRays(benchmark::State& state) { RenderFrames(state, false); }
void BM_PrimaryRaysShadows(benchmark::State& state) { RenderFrames(state, true); }

BENCHMARK(BM_PrimaryRays)
    ->Name("BM_PrimaryRays/640x480")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_PrimaryRaysShadows)
    ->Name("BM_PrimaryRaysShadows/640x480")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

}  // namespace
}  // namespace rayset::scene

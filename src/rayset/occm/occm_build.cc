#include "rayset/occm/occm_build.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"
#include "rayset/core/progress.h"
#include "rayset/raysets/occm_depth_parallel.h"
#include "rayset/scene/scene_objects.h"

namespace rayset::occm {
namespace {

using raysets::Occm;
using raysets::OccmCylinder;
using raysets::OccmRayset;

const scene::TriangleMesh& ObjectMesh(const scene::Scene& scene, int object_id) {
  return scene::ObjectMesh(scene, object_id, "an OCCM is built around a mesh object");
}

}  // namespace

void OccmBuildOptions::Check() const {
  sampling.Check();
  CheckInput(depth_bits == 8 || depth_bits == 16, "depth bits {} must be 8 or 16", depth_bits);
  CheckInput(coverage_rays >= 1 && coverage_rays <= 16, "coverage rays {} must lie in [1, 16]",
             coverage_rays);
  CheckInput(std::isfinite(margin) && margin >= 0 && margin < 1,
             "cylinder margin {} must lie in [0, 1)", margin);
  shading.Check();
}

OccmRayset OccmRaysetForObject(const scene::Scene& scene, int object_id,
                               const OccmBuildOptions& options) {
  options.Check();
  const scene::TriangleMesh& mesh = ObjectMesh(scene, object_id);
  OccmCylinder cylinder = raysets::BoundingCylinder(mesh.vertices, Vec3::UnitZ(), options.margin);
  const raysets::OccmSize size = raysets::DeriveOccmSize(cylinder, options.sampling);
  // Square cells: grow the radius or the height to the larger of the two spacings.
  const double cell = std::max(2 * cylinder.radius_m / size.mosaics, cylinder.height_m / size.rows);
  cylinder.radius_m = cell * size.mosaics / 2;
  cylinder.height_m = cell * size.rows;
  return OccmRayset(cylinder, size);
}

namespace {

// Traces the samples of one angle α_j of an OCCM in the scene.
class AngleTracer {
 public:
  AngleTracer(const scene::Scene& scene, const OccmRayset& rayset, const OccmBuildOptions& options,
              int j, Occm* occm)
      : scene_(scene),
        rayset_(rayset),
        options_(options),
        size_(rayset.size()),
        j_(j),
        occm_(*occm),
        u_(3),
        hits_(std::size_t(size_.mosaics) * size_.rows, 0) {
    u_[1] = rayset.Angle(j);
  }

  // One ray through each cell's centre.
  void TraceCentres() {
    for (int i = 0; i < size_.mosaics; ++i) {
      const double r_i = rayset_.Radius(i);
      for (int k = 0; k < size_.rows; ++k) {
        Vec3 color;
        double depth;
        if (!Trace(r_i, rayset_.Height(k), r_i, &color, &depth)) continue;
        hits_[std::size_t(i) * size_.rows + k] = 1;
        Store(i, k, color, depth);
      }
    }
  }

  // The cells on the silhouette (whose centre ray and a neighbour's disagree), n × n rays each,
  // evenly spread; their coverage is the fraction that hits. After TraceCentres.
  void TraceSilhouettes() {
    const int n = options_.coverage_rays;
    const double radius_step = rayset_.radius_step_m(), row_step = rayset_.row_step_m();
    for (int i = 0; i < size_.mosaics; ++i) {
      const double r_i = rayset_.Radius(i);
      for (int k = 0; k < size_.rows; ++k) {
        if (!OnSilhouette(i, k)) continue;
        Vec3 sum = Vec3::Zero();
        double depth_sum = 0;
        int count = 0;
        for (int a = 0; a < n; ++a) {
          for (int b = 0; b < n; ++b) {
            Vec3 color;
            double depth;
            const double dr = ((a + 0.5) / n - 0.5) * radius_step;
            const double dv = ((b + 0.5) / n - 0.5) * row_step;
            if (!Trace(r_i + dr, rayset_.Height(k) + dv, r_i, &color, &depth)) continue;
            sum += color;
            depth_sum += depth;
            ++count;
          }
        }
        // A centre ray's hit between the cell's rays keeps the least coverage there is.
        if (count > 0) Store(i, k, sum / count, depth_sum / count);
        if (count > 0 || HitAt(i, k)) {
          occm_.set_coverage(i, j_, k,
                             std::uint8_t(std::lround(255.0 * std::max(count, 1) / (n * n))));
        }
      }
    }
  }

 private:
  // The ray through (r, α_j, v) and, when it hits inside the cylinder, its colour (linear) and
  // its depth from the start of the ray at r_i (the lines of one angle are parallel: a point of
  // the line at r is √(R² − r²) past its start before the axis's perpendicular).
  bool Trace(double r, double v, double r_i, Vec3* color, double* depth) {
    u_[0] = r;
    u_[2] = v;
    const Ray ray = rayset_.Support(u_);
    const double half_chord = rayset_.ChordLength(r) / 2;
    // Only what lies inside the cylinder belongs to the object's rays.
    const scene::SurfaceHit hit = scene_.Intersect(ray, 2 * half_chord);
    if (hit.object_id < 0) return false;
    *color = scene_.Shade(ray, hit, options_.shading);
    const double radius = rayset_.cylinder().radius_m;
    *depth = hit.distance - half_chord + std::sqrt(std::max(0.0, radius * radius - r_i * r_i));
    return true;
  }

  void Store(int i, int k, const Vec3& color, double depth) {
    const float rgb[3] = {float(color[0]), float(color[1]), float(color[2])};
    occm_.set_sample(i, j_, k, rgb, std::clamp(depth, 0.0, rayset_.ChordLength(rayset_.Radius(i))));
  }

  bool HitAt(int i, int k) const {
    return i >= 0 && i < size_.mosaics && k >= 0 && k < size_.rows &&
           hits_[std::size_t(i) * size_.rows + k];
  }

  bool OnSilhouette(int i, int k) const {
    const bool centre = HitAt(i, k);
    for (int di = -1; di <= 1; ++di)
      for (int dk = -1; dk <= 1; ++dk)
        if (HitAt(i + di, k + dk) != centre) return true;
    return false;
  }

  const scene::Scene& scene_;
  const OccmRayset& rayset_;
  const OccmBuildOptions& options_;
  const raysets::OccmSize& size_;
  const int j_;
  Occm& occm_;
  Params u_;                        // (r, α_j, v), the support function's parameters
  std::vector<std::uint8_t> hits_;  // the centre ray of cell (i, k) hits, at [i · rows + k]
};

}  // namespace

Occm BuildOccmFromScene(const scene::Scene& scene, const OccmRayset& rayset,
                        const OccmBuildOptions& options) {
  options.Check();
  Occm occm(rayset, options.depth_bits);
  std::unique_ptr<Progress> progress;
  if (!options.progress_label.empty())
    progress =
        std::make_unique<Progress>(options.progress_label, std::int64_t(rayset.size().angles));
  ParallelFor(0, rayset.size().angles, [&](std::int64_t j) {
    AngleTracer tracer(scene, rayset, options, int(j), &occm);
    tracer.TraceCentres();
    if (options.coverage_rays > 1) tracer.TraceSilhouettes();
    if (progress) progress->Advance();
  });
  return occm;
}

scene::ParallelCamera DepthParallelCamera(const OccmRayset& rayset, int j, double plane_distance_m,
                                          int pixels_per_cell) {
  CheckInput(pixels_per_cell >= 1, "{} pixels a cell is below 1", pixels_per_cell);
  const raysets::OccmSize& size = rayset.size();
  const OccmCylinder& cylinder = rayset.cylinder();
  // The scanner for angle α_j: looking along θ = α_j − π/2, image x = −(cos α_j, sin α_j),
  // image y down the axis (as DepthParallelRay describes).
  const double alpha = rayset.Angle(j);
  const Mat3& frame = cylinder.world_from_cylinder.linear();
  scene::ParallelCamera camera;
  camera.width = size.mosaics * pixels_per_cell;
  camera.height = size.rows * pixels_per_cell;
  camera.pixel_size_m = rayset.radius_step_m() / pixels_per_cell;
  camera.cx = camera.width / 2.0;
  camera.cy = camera.height / 2.0;
  const Vec3 forward = frame * Vec3(std::sin(alpha), -std::cos(alpha), 0);
  camera.world_from_cam.linear().col(0) = frame * Vec3(-std::cos(alpha), -std::sin(alpha), 0);
  camera.world_from_cam.linear().col(1) = -frame.col(2);
  camera.world_from_cam.linear().col(2) = forward;
  camera.world_from_cam.translation() =
      cylinder.world_from_cylinder.translation() - plane_distance_m * forward;
  return camera;
}

Occm BuildOccmFromDepthParallelImages(const scene::Scene& scene, const OccmRayset& rayset,
                                      const OccmBuildOptions& options) {
  options.Check();
  const raysets::OccmSize& size = rayset.size();
  const OccmCylinder& cylinder = rayset.cylinder();
  const double cell = rayset.radius_step_m();
  CheckInput(std::abs(cell - rayset.row_step_m()) <= 1e-9 * cell,
             "depth parallel images need square cells: radial spacing {} m, vertical {} m", cell,
             rayset.row_step_m());
  const double plane_distance = 1.01 * cylinder.radius_m;
  std::vector<raysets::DepthParallelImage> images(size.angles);
  std::unique_ptr<Progress> progress;
  if (!options.progress_label.empty()) {
    progress = std::make_unique<Progress>(options.progress_label, std::int64_t(size.angles));
  }
  for (int j = 0; j < size.angles; ++j) {
    const scene::RenderedView view = scene::RenderParallel(
        scene, DepthParallelCamera(rayset, j, plane_distance), options.shading);
    images[j].color = view.color;
    images[j].depth = view.depth_z;
    images[j].plane_distance_m = plane_distance;
    if (progress) progress->Advance();
  }
  return raysets::OccmFromDepthParallelImages(rayset, images, options.depth_bits);
}

}  // namespace rayset::occm

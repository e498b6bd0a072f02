#include "apps/rayset/occm_pipeline.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include <fmt/format.h>

#include "apps/rayset/cli_util.h"
#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/parallel.h"
#include "rayset/core/progress.h"
#include "rayset/render/field_eval.h"
#include "rayset/scene/camera_render.h"

namespace rayset::cli {
namespace {

using raysets::Occm;
using raysets::OccmCylinder;
using raysets::OccmRayset;

const scene::TriangleMesh& ObjectMesh(const scene::Scene& scene, int object_id) {
  CheckInput(object_id >= 0 && object_id < int(scene.objects().size()),
             "object {} is not in the scene ({} objects)", object_id, scene.objects().size());
  const scene::Scene::Object& object = scene.objects()[object_id];
  CheckInput(object.kind == scene::Scene::ObjectKind::kMesh,
             "object {} ('{}') is not a mesh; an OCCM is built around a mesh object", object_id,
             object.name);
  return scene.meshes()[object.index];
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

int FindOccmObject(const scene::Scene& scene, const std::string& name_or_id) {
  const auto& objects = scene.objects();
  std::string names;
  std::vector<int> meshes;
  for (std::size_t id = 0; id < objects.size(); ++id) {
    names += fmt::format("{}{} '{}'", id == 0 ? "" : ", ", id, objects[id].name);
    if (objects[id].kind == scene::Scene::ObjectKind::kMesh) meshes.push_back(int(id));
    if (!name_or_id.empty() &&
        (objects[id].name == name_or_id || std::to_string(id) == name_or_id)) {
      return int(id);
    }
  }
  CheckInput(name_or_id.empty(), "the scene has no object '{}' (objects: {})", name_or_id, names);
  CheckInput(meshes.size() == 1, "the scene has {} meshes; name the object (objects: {})",
             meshes.size(), names);
  return meshes[0];
}

int CountBoundaryEdges(const scene::Scene& scene, int object_id) {
  const scene::TriangleMesh& mesh = ObjectMesh(scene, object_id);
  // Merge vertices at the same position, up to rounding (files and tessellations often split
  // them at seams): positions are compared on a grid of 10⁻⁷ of the mesh's size.
  const double cell = 1e-7 * std::max(mesh.bounds().diagonal().norm(), 1e-300);
  std::map<std::array<std::int64_t, 3>, int> unique;
  std::vector<int> canonical(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vec3 p = mesh.vertices[v] / cell;
    const std::array<std::int64_t, 3> key = {std::llround(p.x()), std::llround(p.y()),
                                             std::llround(p.z())};
    canonical[v] = unique.emplace(key, int(unique.size())).first->second;
  }
  std::map<std::pair<int, int>, int> edges;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) {
      const int a = canonical[t[e]], b = canonical[t[(e + 1) % 3]];
      if (a != b) ++edges[{std::min(a, b), std::max(a, b)}];
    }
  }
  return int(
      std::count_if(edges.begin(), edges.end(), [](const auto& edge) { return edge.second == 1; }));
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

Occm BuildOccmFromScene(const scene::Scene& scene, const OccmRayset& rayset,
                        const OccmBuildOptions& options) {
  options.Check();
  const raysets::OccmSize& size = rayset.size();
  const int rows = size.rows, n = options.coverage_rays;
  Occm occm(rayset, options.depth_bits);
  std::unique_ptr<Progress> progress;
  if (!options.progress_label.empty()) {
    progress = std::make_unique<Progress>(options.progress_label, std::int64_t(size.angles));
  }
  ParallelFor(0, size.angles, [&](std::int64_t j) {
    // The ray through (r, α_j, v) and, when it hits inside the cylinder, its colour (linear) and
    // its depth from the start of the ray at r_i (the lines of one angle are parallel: a point
    // of the line at r is √(R² − r²) past its start before the axis's perpendicular).
    Params u(3);
    u[1] = rayset.Angle(int(j));
    const double radius = rayset.cylinder().radius_m;
    auto trace = [&](double r, double v, double r_i, Vec3* color, double* depth) {
      u[0] = r;
      u[2] = v;
      const Ray ray = rayset.Support(u);
      const double half_chord = rayset.ChordLength(r) / 2;
      // Only what lies inside the cylinder belongs to the object's rays.
      const scene::SurfaceHit hit = scene.Intersect(ray, 2 * half_chord);
      if (hit.object_id < 0) return false;
      *color = scene.Shade(ray, hit, options.shading);
      *depth = hit.distance - half_chord + std::sqrt(std::max(0.0, radius * radius - r_i * r_i));
      return true;
    };
    auto store = [&](int i, int k, const Vec3& color, double depth) {
      std::uint8_t* rgb = occm.color_column(i, int(j)) + 3 * k;
      for (int ch = 0; ch < 3; ++ch) rgb[ch] = raysets::LinearToSrgbCode(float(color[ch]));
      const double chord = rayset.ChordLength(rayset.Radius(i));
      occm.set_depth_code(
          i, int(j), k,
          raysets::QuantizeDepth(std::clamp(depth, 0.0, chord), chord, options.depth_bits));
    };
    std::vector<std::uint8_t> hits(std::size_t(size.mosaics) * rows, 0);
    for (int i = 0; i < size.mosaics; ++i) {
      const double r_i = rayset.Radius(i);
      for (int k = 0; k < rows; ++k) {
        Vec3 color;
        double depth;
        if (!trace(r_i, rayset.Height(k), r_i, &color, &depth)) continue;
        hits[std::size_t(i) * rows + k] = 1;
        store(i, k, color, depth);
      }
    }
    if (n == 1) {
      if (progress) progress->Advance();
      return;
    }
    // The silhouette samples' cells, n × n rays each, evenly spread.
    auto hit_at = [&](int i, int k) {
      return i >= 0 && i < size.mosaics && k >= 0 && k < rows && hits[std::size_t(i) * rows + k];
    };
    const double radius_step = rayset.radius_step_m(), row_step = rayset.row_step_m();
    for (int i = 0; i < size.mosaics; ++i) {
      const double r_i = rayset.Radius(i);
      for (int k = 0; k < rows; ++k) {
        const bool centre = hit_at(i, k);
        bool silhouette = false;
        for (int di = -1; di <= 1 && !silhouette; ++di)
          for (int dk = -1; dk <= 1 && !silhouette; ++dk)
            silhouette = hit_at(i + di, k + dk) != centre;
        if (!silhouette) continue;
        Vec3 sum = Vec3::Zero();
        double depth_sum = 0;
        int count = 0;
        for (int a = 0; a < n; ++a) {
          for (int b = 0; b < n; ++b) {
            Vec3 color;
            double depth;
            const double dr = ((a + 0.5) / n - 0.5) * radius_step;
            const double dv = ((b + 0.5) / n - 0.5) * row_step;
            if (!trace(r_i + dr, rayset.Height(k) + dv, r_i, &color, &depth)) continue;
            sum += color;
            depth_sum += depth;
            ++count;
          }
        }
        // A centre ray's hit between the cell's rays keeps the least coverage there is.
        if (count > 0) store(i, k, sum / count, depth_sum / count);
        if (count > 0 || centre) {
          occm.set_coverage(i, int(j), k,
                            std::uint8_t(std::lround(255.0 * std::max(count, 1) / (n * n))));
        }
      }
    }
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

OccmViewComparison CompareOccmViewWithRayTracing(const scene::Scene& scene, int object_id,
                                                 const PinholeCamera& camera,
                                                 const render::OccmView& view,
                                                 const scene::ShadingOptions& shading,
                                                 int supersampling) {
  CheckInput(supersampling >= 1, "supersampling {} is below 1", supersampling);
  const int width = camera.width(), height = camera.height(), n = supersampling;
  CheckInput(view.color.width() == width && view.color.height() == height &&
                 view.mask.width() == width && view.mask.height() == height,
             "the OCCM view is not {}x{}", width, height);
  Intrinsics fine = camera.intrinsics();
  CheckInput(!fine.has_distortion(), "the comparison needs an ideal pinhole");
  fine.width *= n;
  fine.height *= n;
  fine.fx *= n;
  fine.fy *= n;
  fine.cx *= n;
  fine.cy *= n;
  const scene::RenderedView traced =
      scene::RenderPinhole(scene, PinholeCamera(fine, camera.world_from_cam()), shading);
  ImageF truth(width, height, 3, 0.f);
  ImageU8 truth_mask(width, height, 1);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      int hits = 0;
      Vec3 sum = Vec3::Zero();
      for (int sy = 0; sy < n; ++sy) {
        for (int sx = 0; sx < n; ++sx) {
          if (traced.object_id.at(x * n + sx, y * n + sy) != object_id) continue;
          ++hits;
          for (int ch = 0; ch < 3; ++ch) sum[ch] += traced.color.at(x * n + sx, y * n + sy, ch);
        }
      }
      truth_mask.at(x, y) = 2 * hits >= n * n ? 255 : 0;
      for (int ch = 0; ch < 3; ++ch) truth.at(x, y, ch) = hits > 0 ? float(sum[ch] / hits) : 0.f;
    }
  }
  const ImageU8 truth8 = LinearToSrgb8(truth);
  OccmViewComparison result;
  double both_squared = 0, silhouette_squared = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const bool in_truth = truth_mask.at(x, y) != 0, in_view = view.mask.at(x, y) != 0;
      result.truth_pixels += in_truth;
      result.occm_pixels += in_view;
      if (!in_truth) continue;
      double squared = 0;
      for (int ch = 0; ch < 3; ++ch) {
        const double e = double(truth8.at(x, y, ch)) - double(view.color.at(x, y, ch));
        squared += e * e;
      }
      silhouette_squared += squared;
      if (in_view) {
        both_squared += squared;
        ++result.both_pixels;
      }
    }
  }
  auto psnr = [](double squared, std::int64_t pixels) {
    if (pixels == 0) return 0.0;
    return 10 * std::log10(255.0 * 255.0 * 3.0 * double(pixels) / std::max(squared, 1e-12));
  };
  result.psnr_db = psnr(both_squared, result.both_pixels);
  result.silhouette_psnr_db = psnr(silhouette_squared, result.truth_pixels);
  const std::int64_t either = result.truth_pixels + result.occm_pixels - result.both_pixels;
  result.iou = either == 0 ? 1 : double(result.both_pixels) / double(either);
  return result;
}

void OrbitOptions::Check() const {
  CheckInput(frames >= 1, "orbit frames {} must be at least 1", frames);
  CheckInput(width_px > 0 && height_px > 0, "orbit image size {}x{} must be positive", width_px,
             height_px);
  CheckInput(std::isfinite(distance_radii) && distance_radii > 1,
             "orbit distance {} radii must be above 1 (outside the cylinder)", distance_radii);
  CheckInput(std::isfinite(height_fraction) && std::abs(height_fraction) <= 1,
             "orbit height {} must lie within ±1 of the half height", height_fraction);
  CheckInput(std::isfinite(fill) && fill > 0, "orbit fill {} must be positive", fill);
}

std::vector<PinholeCamera> OrbitCameras(const OccmCylinder& cylinder, const OrbitOptions& options) {
  options.Check();
  const double distance = options.distance_radii * cylinder.radius_m;
  const double z = options.height_fraction * cylinder.height_m / 2;
  // The cylinder's height, seen at the axis's distance, spans `fill` of the image (and the height
  // offset twice, so the view looking level still holds the whole height).
  Intrinsics k;
  k.width = options.width_px;
  k.height = options.height_px;
  k.fx = k.fy = options.fill * options.height_px * distance / (cylinder.height_m + 2 * std::abs(z));
  k.cx = k.width / 2.0;
  k.cy = k.height / 2.0;
  const Isometry3& frame = cylinder.world_from_cylinder;
  std::vector<PinholeCamera> cameras;
  for (int f = 0; f < options.frames; ++f) {
    const double angle = 2 * std::numbers::pi * f / options.frames;
    const Vec3 center = frame * Vec3(distance * std::cos(angle), distance * std::sin(angle), z);
    const Vec3 target = frame * Vec3(0, 0, z);
    cameras.emplace_back(k, LookAt(center, target, frame.linear().col(2)));
  }
  return cameras;
}

std::vector<std::string> WriteOccmVideo(const Occm& occm, const std::vector<PinholeCamera>& cameras,
                                        const std::string& dir, const std::string& video_name,
                                        double fps,
                                        const render::OccmRenderOptions& render_options) {
  CheckInput(!cameras.empty(), "no cameras to render");
  PrepareOutputDir(dir);
  render::OccmRenderer renderer(occm, render_options);
  std::vector<std::string> paths;
  std::vector<ImageU8> frames;
  render::OccmView view;
  for (std::size_t f = 0; f < cameras.size(); ++f) {
    renderer.Render(cameras[f], &view);
    paths.push_back(JoinPath(dir, fmt::format("frame_{:04d}.png", f)));
    WriteImage(paths.back(), view.color);
    if (!video_name.empty()) frames.push_back(view.color.Clone());
  }
  if (!video_name.empty()) render::WriteMp4(JoinPath(dir, video_name), frames, fps);
  return paths;
}

OccmTurnaround WriteOccmTurnaround(const scene::Scene& scene, const std::string& object,
                                   const std::string& dir, const OccmBuildOptions& build,
                                   const OrbitOptions& orbit) {
  const int object_id = FindOccmObject(scene, object);
  const OccmRayset rayset = OccmRaysetForObject(scene, object_id, build);
  const Occm occm = BuildOccmFromScene(scene, rayset, build);
  PrepareOutputDir(dir);
  OccmTurnaround result;
  result.size = rayset.size();
  result.occm_path = JoinPath(dir, "occm.occm");
  raysets::WriteOccm(result.occm_path, occm);
  result.frame_paths =
      WriteOccmVideo(occm, OrbitCameras(rayset.cylinder(), orbit), dir, "turnaround.mp4");
  result.video_path = JoinPath(dir, "turnaround.mp4");
  return result;
}

}  // namespace rayset::cli

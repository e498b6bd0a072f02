#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "rayset/core/ray.h"
#include "rayset/scene/light.h"
#include "rayset/scene/material.h"
#include "rayset/scene/motion.h"
#include "rayset/scene/shapes.h"
#include "rayset/scene/texture.h"
#include "rayset/scene/triangle_mesh.h"

namespace rayset::scene {

// What a ray sees first.
struct SurfaceHit {
  // Distance along the unit ray direction, in metres.
  double distance = std::numeric_limits<double>::infinity();
  Vec3 point = Vec3::Zero();
  // Unit world normals on the side the ray came from: the geometric one, and the one used for
  // shading (interpolated vertex normals on meshes, the geometric one elsewhere).
  Vec3 geometric_normal = Vec3::UnitZ();
  Vec3 normal = Vec3::UnitZ();
  TexturePoint texture;
  // Index into Scene::objects().
  int object_id = -1;
  // The primitive hit within the object: a mesh's triangle (index into TriangleMesh::triangles),
  // a rectangle's or a box's triangle (two per face); 0 for a sphere.
  int primitive_id = -1;
};

// How rays are shaded.
struct ShadingOptions {
  // Hard shadows: a light counts only where an occlusion ray towards it is free.
  bool shadows = true;
  // Linear RGB radiance of rays that hit nothing.
  Vec3 background = Vec3::Zero();
  // Throws InputError for a negative or non-finite background.
  void Check() const;
};

// The attributes of one traced ray, as in the channels of core/attributes.h.
struct RaySample {
  // Linear RGB radiance.
  Vec3 color = Vec3::Zero();
  // Distance along the ray to the first hit; +inf when nothing is hit.
  double depth_m = std::numeric_limits<double>::infinity();
  // Unit shading normal facing the ray (zero when nothing is hit).
  Vec3 normal = Vec3::Zero();
  int object_id = -1;
};

// A ray-traced scene: analytic spheres, rectangles and boxes, triangle meshes, each with a
// material, lit by point and directional lights plus an ambient term. Embree's BVH finds the
// first primitive along a ray; the hit itself is recomputed in double precision from the
// primitive (sphere, face plane, triangle), so depth matches the closed forms.
//
// Radiance leaving a point x towards the viewer ω_o:
//   L = ρ(x) · L_ambient + Σ_lights f(ω_i, ω_o) · E_i · max(0, n · ω_i) · V_i(x),
// f the Blinn-Phong BRDF of material.h, E_i the light's irradiance, V_i its visibility (1 without
// shadows). Build it with the Add functions (and SetMotion for objects that move), then
// Commit(); tracing is thread-safe, SetTime is not (call it between renders).
class Scene {
 public:
  enum class ObjectKind { kSphere, kRectangle, kBox, kMesh };
  struct Object {
    ObjectKind kind = ObjectKind::kSphere;
    // Index into the list of its kind.
    int index = 0;
    Material material;
    std::string name;
  };

  Scene();
  ~Scene();
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;

  // Each returns the new object's id; each throws InputError for an invalid shape or material,
  // and Error after Commit().
  int AddSphere(const Sphere& sphere, const Material& material, std::string name);
  int AddRectangle(const Rectangle& rectangle, const Material& material, std::string name);
  int AddBox(const Box& box, const Material& material, std::string name);
  int AddMesh(TriangleMesh mesh, const Material& material, std::string name);
  void AddLight(const Light& light);
  // L_ambient above, linear RGB.
  void SetAmbient(const Vec3& rgb);
  // Object `id` moves: at time t its points are x ↦ A + M(t) (x − A), M(t) = motion.At(t) and
  // A its anchor (Anchor below), so the motion's rotation turns the object about its anchor.
  // Its textures move with it. Throws InputError for an unknown id, and Error after Commit().
  void SetMotion(int id, Motion motion);

  // Builds the BVH. Throws InputError for a scene with no objects.
  void Commit();
  bool committed() const;

  const std::vector<Object>& objects() const;
  const std::vector<Light>& lights() const;
  const Vec3& ambient() const;
  const std::vector<TriangleMesh>& meshes() const;
  // The bounds of all objects where they were added (at rest).
  Bounds3 bounds() const;

  // Whether any object moves (SetMotion).
  bool has_motion() const;
  // Places every moving object where its motion has it at `time_s` (seconds); what Intersect,
  // Trace and the renderers see from then on. Cheap: only the top level of the BVH is rebuilt.
  // Not thread-safe with tracing. Throws Error before Commit(), InputError for a non-finite time.
  void SetTime(double time_s);
  double time_s() const;
  // The point object `id` turns about: the centre of a sphere, box or rectangle, the centre of
  // the bottom of a mesh's bounding box (its base, as MeshPlacement sets it), at rest.
  Vec3 Anchor(int id) const;
  // Where object `id` is at the current time: world points from its points at rest.
  Isometry3 WorldFromRest(int id) const;

  // The first hit along `ray` with distance in (0, max_distance); object_id −1 when none.
  SurfaceHit Intersect(const Ray& ray,
                       double max_distance = std::numeric_limits<double>::infinity()) const;
  // Whether anything lies along origin + t · direction (unit) for t ∈ (0, distance).
  bool Occluded(const Vec3& origin, const Vec3& direction, double distance) const;
  // The radiance towards the ray's origin from `hit` (the equation above).
  Vec3 Shade(const Ray& ray, const SurfaceHit& hit, const ShadingOptions& options) const;
  // Intersect, then Shade: colour, depth, normal and object id of one ray.
  RaySample Trace(const Ray& ray, const ShadingOptions& options) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rayset::scene

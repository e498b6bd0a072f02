#include "rayset/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <embree3/rtcore.h>

#include "rayset/core/error.h"

namespace rayset::scene {
namespace {

// Embree reports errors through a callback; they are internal failures, not bad input.
void ThrowOnEmbreeError(RTCDevice device, const char* what) {
  const RTCError code = rtcGetDeviceError(device);
  if (code != RTC_ERROR_NONE) throw Error(fmt::format("Embree error {} in {}", int(code), what));
}

// User geometry for spheres: the BVH gets the sphere's box, and the intersection callback
// solves the quadratic in double precision on Embree's (float) ray.
void SphereBounds(const RTCBoundsFunctionArguments* args) {
  const Sphere& sphere = *static_cast<const Sphere*>(args->geometryUserPtr);
  RTCBounds* box = args->bounds_o;
  box->lower_x = float(sphere.center.x() - sphere.radius_m);
  box->lower_y = float(sphere.center.y() - sphere.radius_m);
  box->lower_z = float(sphere.center.z() - sphere.radius_m);
  box->upper_x = float(sphere.center.x() + sphere.radius_m);
  box->upper_y = float(sphere.center.y() + sphere.radius_m);
  box->upper_z = float(sphere.center.z() + sphere.radius_m);
  // Float rounding must not cut the sphere: widen by a few ulps.
  const float pad = 1e-6f * float(1 + sphere.center.cwiseAbs().maxCoeff() + sphere.radius_m);
  box->lower_x -= pad, box->lower_y -= pad, box->lower_z -= pad;
  box->upper_x += pad, box->upper_y += pad, box->upper_z += pad;
}

// The sphere hit of ray i of an Embree ray packet, as a distance in the packet's units of t.
std::optional<std::pair<double, Vec3>> SphereHitOfPacketRay(const Sphere& sphere, RTCRayN* rays,
                                                            unsigned n, unsigned i) {
  const Vec3 origin(RTCRayN_org_x(rays, n, i), RTCRayN_org_y(rays, n, i),
                    RTCRayN_org_z(rays, n, i));
  const Vec3 direction(RTCRayN_dir_x(rays, n, i), RTCRayN_dir_y(rays, n, i),
                       RTCRayN_dir_z(rays, n, i));
  const double length = direction.norm();
  if (!(length > 0)) return std::nullopt;
  const auto hit =
      IntersectSphere(sphere, Ray(origin, direction), double(RTCRayN_tnear(rays, n, i)) * length,
                      double(RTCRayN_tfar(rays, n, i)) * length);
  if (!hit) return std::nullopt;
  return std::make_pair(hit->distance / length, hit->normal);
}

void SphereIntersect(const RTCIntersectFunctionNArguments* args) {
  const Sphere& sphere = *static_cast<const Sphere*>(args->geometryUserPtr);
  RTCRayN* rays = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hits = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const auto hit = SphereHitOfPacketRay(sphere, rays, args->N, i);
    if (!hit) continue;
    RTCRayN_tfar(rays, args->N, i) = float(hit->first);
    RTCHitN_Ng_x(hits, args->N, i) = float(hit->second.x());
    RTCHitN_Ng_y(hits, args->N, i) = float(hit->second.y());
    RTCHitN_Ng_z(hits, args->N, i) = float(hit->second.z());
    RTCHitN_u(hits, args->N, i) = 0;
    RTCHitN_v(hits, args->N, i) = 0;
    RTCHitN_primID(hits, args->N, i) = args->primID;
    RTCHitN_geomID(hits, args->N, i) = args->geomID;
    RTCHitN_instID(hits, args->N, i, 0) = args->context->instID[0];
  }
}

void SphereOccluded(const RTCOccludedFunctionNArguments* args) {
  const Sphere& sphere = *static_cast<const Sphere*>(args->geometryUserPtr);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    if (SphereHitOfPacketRay(sphere, args->ray, args->N, i))
      RTCRayN_tfar(args->ray, args->N, i) = -std::numeric_limits<float>::infinity();
  }
}

// The triangles Embree traces for a rectangle (2) or a box (12, two per face, face f's
// triangles are primitives 2f and 2f + 1).
void AppendRectangleTriangles(const Rectangle& r, TriangleMesh* mesh) {
  const int base = int(mesh->vertices.size());
  mesh->vertices.push_back(r.corner);
  mesh->vertices.push_back(r.corner + r.edge_u);
  mesh->vertices.push_back(r.corner + r.edge_u + r.edge_v);
  mesh->vertices.push_back(r.corner + r.edge_v);
  mesh->triangles.emplace_back(base, base + 1, base + 2);
  mesh->triangles.emplace_back(base, base + 2, base + 3);
}

// Möller–Trumbore in double precision: distance and barycentrics (b1, b2) of vertices 1 and 2.
std::optional<Vec3> IntersectTriangle(const Vec3& p0, const Vec3& p1, const Vec3& p2,
                                      const Ray& ray) {
  const Vec3 e1 = p1 - p0, e2 = p2 - p0;
  const Vec3 p = ray.direction.cross(e2);
  const double determinant = e1.dot(p);
  if (determinant == 0) return std::nullopt;
  const Vec3 s = ray.origin - p0;
  const Vec3 q = s.cross(e1);
  const double inverse = 1 / determinant;
  return Vec3(e2.dot(q) * inverse, s.dot(p) * inverse, ray.direction.dot(q) * inverse);
}

// Whether Embree may be handed the ray: it asserts (and aborts the process) on a ray whose
// origin or direction is not finite in single precision. Inputs are bounded where they are
// read (core/limits.h); this keeps a ray that escapes those bounds a miss, not a crash.
bool EmbreeCanTrace(const Vec3& origin, const Vec3& direction, double distance) {
  constexpr double kLargest = 1e18;  // well inside float's range, as Embree wants
  return origin.cwiseAbs().maxCoeff() < kLargest && direction.cwiseAbs().maxCoeff() < kLargest &&
         direction.cwiseAbs().maxCoeff() > 0 && !std::isnan(distance) && distance >= 0;
}

}  // namespace

void ShadingOptions::Check() const {
  CheckInput(background.allFinite() && background.minCoeff() >= 0,
             "background colour ({}, {}, {}) must be >= 0", background.x(), background.y(),
             background.z());
}

struct Scene::Impl {
  std::vector<Object> objects;
  std::vector<Sphere> spheres;
  std::vector<Rectangle> rectangles;
  std::vector<Box> boxes;
  std::vector<TriangleMesh> meshes;
  std::vector<Light> lights;
  Vec3 ambient = Vec3::Zero();
  Bounds3 bounds;
  // Offset of occlusion rays from the surface, relative to the scene's size.
  double ray_epsilon_m = 1e-6;
  // Per object: its motion (empty for a still object) and where it is at `time_s`.
  std::vector<Motion> motions;
  std::vector<Isometry3> world_from_rest;
  double time_s = 0;
  RTCDevice device = nullptr;
  // The scene traced. Without motion it holds every object's geometry; with motion it holds
  // only instances: one of `still_scene` (every still object) and one per moving object (of its
  // own scene, in `object_scenes`), whose transforms SetTime updates. Geometry ids are object
  // ids in every scene.
  RTCScene rtc_scene = nullptr;
  RTCScene still_scene = nullptr;
  std::vector<RTCScene> object_scenes;
  // Per object: its instance in `rtc_scene` when it moves, nullptr otherwise.
  std::vector<RTCGeometry> instances;

  ~Impl() {
    for (RTCGeometry instance : instances)
      if (instance != nullptr) rtcReleaseGeometry(instance);
    for (RTCScene scene : object_scenes)
      if (scene != nullptr) rtcReleaseScene(scene);
    if (still_scene != nullptr) rtcReleaseScene(still_scene);
    if (rtc_scene != nullptr) rtcReleaseScene(rtc_scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }

  bool Moves(int id) const { return !motions[std::size_t(id)].empty(); }

  void CheckMutable() const {
    if (rtc_scene != nullptr) throw Error("scene objects cannot be added after Commit()");
  }

  int AddObject(ObjectKind kind, int index, const Material& material, std::string name) {
    material.Check();
    objects.push_back({kind, index, material, std::move(name)});
    motions.emplace_back();
    world_from_rest.push_back(Isometry3::Identity());
    return int(objects.size()) - 1;
  }

  void AttachTriangles(const TriangleMesh& mesh, RTCScene target, unsigned geometry_id) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), mesh.vertices.size()));
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
      for (int k = 0; k < 3; ++k) vertices[3 * v + k] = float(mesh.vertices[v][k]);
    auto* indices = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), mesh.triangles.size()));
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) indices[3 * t + k] = unsigned(mesh.triangles[t][k]);
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(target, geometry, geometry_id);
    rtcReleaseGeometry(geometry);
  }

  void AttachSphere(const Sphere& sphere, RTCScene target, unsigned geometry_id) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, 1);
    rtcSetGeometryUserData(geometry, const_cast<Sphere*>(&sphere));
    rtcSetGeometryBoundsFunction(geometry, SphereBounds, nullptr);
    rtcSetGeometryIntersectFunction(geometry, SphereIntersect);
    rtcSetGeometryOccludedFunction(geometry, SphereOccluded);
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(target, geometry, geometry_id);
    rtcReleaseGeometry(geometry);
  }

  // Attaches object `id`'s geometry to `target` and widens `bounds` by it.
  void AttachObject(std::size_t id, RTCScene target) {
    const Object& object = objects[id];
    switch (object.kind) {
      case ObjectKind::kSphere: {
        const Sphere& sphere = spheres[object.index];
        AttachSphere(sphere, target, unsigned(id));
        bounds.extend(Vec3(sphere.center.array() - sphere.radius_m));
        bounds.extend(Vec3(sphere.center.array() + sphere.radius_m));
        break;
      }
      case ObjectKind::kRectangle: {
        TriangleMesh triangles;
        AppendRectangleTriangles(rectangles[object.index], &triangles);
        AttachTriangles(triangles, target, unsigned(id));
        bounds.extend(triangles.bounds());
        break;
      }
      case ObjectKind::kBox: {
        TriangleMesh triangles;
        for (int f = 0; f < 6; ++f)
          AppendRectangleTriangles(boxes[object.index].Face(f), &triangles);
        AttachTriangles(triangles, target, unsigned(id));
        bounds.extend(triangles.bounds());
        break;
      }
      case ObjectKind::kMesh:
        AttachTriangles(meshes[object.index], target, unsigned(id));
        bounds.extend(meshes[object.index].bounds());
        break;
    }
  }

  RTCScene NewScene() const {
    RTCScene scene = rtcNewScene(device);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
    return scene;
  }

  // An instance of `scene` in `rtc_scene`, placed by `world_from_instance`, uncommitted.
  RTCGeometry AttachInstance(RTCScene scene, const Isometry3& world_from_instance) {
    RTCGeometry instance = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(instance, scene);
    SetInstanceTransform(instance, world_from_instance);
    rtcAttachGeometry(rtc_scene, instance);
    return instance;
  }

  static void SetInstanceTransform(RTCGeometry instance, const Isometry3& world_from_instance) {
    float column_major[12];
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r) column_major[3 * c + r] = float(world_from_instance(r, c));
    rtcSetGeometryTransform(instance, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, column_major);
    rtcCommitGeometry(instance);
  }

  // The exact hit on the object Embree found, from its primitive and barycentrics. A moving
  // object's hit is found in its rest frame (where Embree's hit normal lies too) and taken to
  // the world; distances are the same in both, the texture point stays the rest frame's.
  SurfaceHit Refine(const Ray& world_ray, const RTCRayHit& candidate) const {
    const int id = int(candidate.hit.geomID);
    if (!Moves(id)) return RefineAtRest(world_ray, candidate);
    const Isometry3& world_from_object = world_from_rest[std::size_t(id)];
    const Isometry3 object_from_world = world_from_object.inverse(Eigen::Isometry);
    SurfaceHit hit = RefineAtRest(
        Ray(object_from_world * world_ray.origin, object_from_world.linear() * world_ray.direction),
        candidate);
    hit.point = world_ray.At(hit.distance);
    hit.geometric_normal = world_from_object.linear() * hit.geometric_normal;
    hit.normal = world_from_object.linear() * hit.normal;
    return hit;
  }

  SurfaceHit RefineAtRest(const Ray& ray, const RTCRayHit& candidate) const {
    SurfaceHit hit;
    hit.object_id = int(candidate.hit.geomID);
    hit.primitive_id = int(candidate.hit.primID);
    const Object& object = objects[hit.object_id];
    const double embree_distance = double(candidate.ray.tfar);
    hit.distance = embree_distance;
    hit.geometric_normal =
        Vec3(candidate.hit.Ng_x, candidate.hit.Ng_y, candidate.hit.Ng_z).normalized();
    if (hit.geometric_normal.dot(ray.direction) > 0) hit.geometric_normal *= -1;
    hit.normal = hit.geometric_normal;
    const auto take = [&](const std::optional<PrimitiveHit>& exact) {
      if (!exact || !std::isfinite(exact->distance)) return;
      hit.distance = exact->distance;
      hit.geometric_normal = hit.normal = exact->normal;
      hit.texture = exact->texture;
    };
    switch (object.kind) {
      case ObjectKind::kSphere:
        take(IntersectSphere(spheres[object.index], ray, 0,
                             std::numeric_limits<double>::infinity()));
        break;
      case ObjectKind::kRectangle:
        take(IntersectRectanglePlane(rectangles[object.index], ray));
        break;
      case ObjectKind::kBox:
        take(IntersectRectanglePlane(boxes[object.index].Face(int(candidate.hit.primID) / 2), ray));
        break;
      case ObjectKind::kMesh: {
        const TriangleMesh& mesh = meshes[object.index];
        const Eigen::Vector3i& t = mesh.triangles[candidate.hit.primID];
        Vec3 barycentric(1 - candidate.hit.u - candidate.hit.v, candidate.hit.u, candidate.hit.v);
        if (const auto exact = IntersectTriangle(mesh.vertices[t[0]], mesh.vertices[t[1]],
                                                 mesh.vertices[t[2]], ray);
            exact && std::isfinite(exact->x())) {
          hit.distance = exact->x();
          barycentric = {1 - exact->y() - exact->z(), exact->y(), exact->z()};
        }
        hit.texture.position = ray.At(hit.distance);
        if (!mesh.uvs.empty()) {
          hit.texture.uv = barycentric[0] * mesh.uvs[t[0]] + barycentric[1] * mesh.uvs[t[1]] +
                           barycentric[2] * mesh.uvs[t[2]];
        }
        const Vec3 smooth =
            (barycentric[0] * mesh.normals[t[0]] + barycentric[1] * mesh.normals[t[1]] +
             barycentric[2] * mesh.normals[t[2]]);
        if (smooth.norm() > 0) {
          hit.normal = smooth.normalized();
          // The shading normal lies on the side the ray came from, as the geometric one.
          if (hit.normal.dot(hit.geometric_normal) < 0) hit.normal *= -1;
        }
        break;
      }
    }
    hit.point = ray.At(hit.distance);
    return hit;
  }
};

Scene::Scene() : impl_(std::make_unique<Impl>()) {}
Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

int Scene::AddSphere(const Sphere& sphere, const Material& material, std::string name) {
  impl_->CheckMutable();
  sphere.Check();
  impl_->spheres.push_back(sphere);
  return impl_->AddObject(ObjectKind::kSphere, int(impl_->spheres.size()) - 1, material,
                          std::move(name));
}

int Scene::AddRectangle(const Rectangle& rectangle, const Material& material, std::string name) {
  impl_->CheckMutable();
  rectangle.Check();
  impl_->rectangles.push_back(rectangle);
  return impl_->AddObject(ObjectKind::kRectangle, int(impl_->rectangles.size()) - 1, material,
                          std::move(name));
}

int Scene::AddBox(const Box& box, const Material& material, std::string name) {
  impl_->CheckMutable();
  box.Check();
  impl_->boxes.push_back(box);
  return impl_->AddObject(ObjectKind::kBox, int(impl_->boxes.size()) - 1, material,
                          std::move(name));
}

int Scene::AddMesh(TriangleMesh mesh, const Material& material, std::string name) {
  impl_->CheckMutable();
  mesh.Check(name.empty() ? std::string("mesh") : name);
  if (mesh.normals.empty()) mesh.ComputeVertexNormals();
  CheckInput(material.diffuse.kind() != Texture::Kind::kImage || !mesh.uvs.empty(),
             "{}: an image texture needs texture coordinates, which the mesh lacks", name);
  impl_->meshes.push_back(std::move(mesh));
  return impl_->AddObject(ObjectKind::kMesh, int(impl_->meshes.size()) - 1, material,
                          std::move(name));
}

void Scene::AddLight(const Light& light) {
  light.Check();
  impl_->lights.push_back(light);
}

void Scene::SetAmbient(const Vec3& rgb) {
  CheckInput(rgb.allFinite() && rgb.minCoeff() >= 0, "ambient light ({}, {}, {}) must be >= 0",
             rgb.x(), rgb.y(), rgb.z());
  impl_->ambient = rgb;
}

void Scene::Commit() {
  Impl& s = *impl_;
  s.CheckMutable();
  CheckInput(!s.objects.empty(), "the scene has no objects");
  s.device = rtcNewDevice(nullptr);
  if (s.device == nullptr) throw Error("Embree: cannot create a device");
  s.rtc_scene = s.NewScene();
  s.bounds.setEmpty();
  const bool any_motion = has_motion();
  if (any_motion) {
    s.still_scene = s.NewScene();
    s.instances.assign(s.objects.size(), nullptr);
    s.object_scenes.assign(s.objects.size(), nullptr);
  }
  for (std::size_t id = 0; id < s.objects.size(); ++id) {
    if (!any_motion) {
      s.AttachObject(id, s.rtc_scene);
    } else if (!s.Moves(int(id))) {
      s.AttachObject(id, s.still_scene);
    } else {
      s.object_scenes[id] = s.NewScene();
      s.AttachObject(id, s.object_scenes[id]);
      rtcCommitScene(s.object_scenes[id]);
      s.instances[id] = s.AttachInstance(s.object_scenes[id], s.world_from_rest[id]);
    }
  }
  if (any_motion) {
    rtcCommitScene(s.still_scene);
    rtcReleaseGeometry(s.AttachInstance(s.still_scene, Isometry3::Identity()));
  }
  rtcCommitScene(s.rtc_scene);
  ThrowOnEmbreeError(s.device, "building the scene");
  s.ray_epsilon_m = 1e-5 * (1 + s.bounds.diagonal().norm() + s.bounds.max().cwiseAbs().maxCoeff());
  if (any_motion) SetTime(s.time_s);
}

void Scene::SetMotion(int id, Motion motion) {
  impl_->CheckMutable();
  CheckInput(id >= 0 && std::size_t(id) < impl_->objects.size(),
             "motion of object {}: the scene has {} objects", id, impl_->objects.size());
  impl_->motions[std::size_t(id)] = std::move(motion);
}

bool Scene::has_motion() const {
  return std::any_of(impl_->motions.begin(), impl_->motions.end(),
                     [](const Motion& motion) { return !motion.empty(); });
}

void Scene::SetTime(double time_s) {
  Impl& s = *impl_;
  if (!committed()) throw Error("Scene::SetTime before Commit()");
  CheckInput(std::isfinite(time_s), "scene time {} must be finite", time_s);
  s.time_s = time_s;
  if (s.instances.empty()) return;
  for (std::size_t id = 0; id < s.objects.size(); ++id) {
    if (!s.Moves(int(id))) continue;
    const Vec3 anchor = Anchor(int(id));
    s.world_from_rest[id] =
        Eigen::Translation3d(anchor) * s.motions[id].At(time_s) * Eigen::Translation3d(-anchor);
    Impl::SetInstanceTransform(s.instances[id], s.world_from_rest[id]);
  }
  rtcCommitScene(s.rtc_scene);
  ThrowOnEmbreeError(s.device, "moving the scene's objects");
}

double Scene::time_s() const { return impl_->time_s; }

Vec3 Scene::Anchor(int id) const {
  const Impl& s = *impl_;
  CheckInput(id >= 0 && std::size_t(id) < s.objects.size(), "object {}: the scene has {} objects",
             id, s.objects.size());
  const Object& object = s.objects[std::size_t(id)];
  switch (object.kind) {
    case ObjectKind::kSphere:
      return s.spheres[object.index].center;
    case ObjectKind::kRectangle: {
      const Rectangle& r = s.rectangles[object.index];
      return r.corner + 0.5 * (r.edge_u + r.edge_v);
    }
    case ObjectKind::kBox:
      return s.boxes[object.index].center;
    case ObjectKind::kMesh: {
      const Bounds3 box = s.meshes[object.index].bounds();
      return Vec3(box.center().x(), box.center().y(), box.min().z());
    }
  }
  return Vec3::Zero();
}

Isometry3 Scene::WorldFromRest(int id) const {
  CheckInput(id >= 0 && std::size_t(id) < impl_->objects.size(),
             "object {}: the scene has {} objects", id, impl_->objects.size());
  return impl_->world_from_rest[std::size_t(id)];
}

bool Scene::committed() const { return impl_->rtc_scene != nullptr; }
const std::vector<Scene::Object>& Scene::objects() const { return impl_->objects; }
const std::vector<Light>& Scene::lights() const { return impl_->lights; }
const Vec3& Scene::ambient() const { return impl_->ambient; }
const std::vector<TriangleMesh>& Scene::meshes() const { return impl_->meshes; }
Bounds3 Scene::bounds() const { return impl_->bounds; }

SurfaceHit Scene::Intersect(const Ray& ray, double max_distance) const {
  if (!committed()) throw Error("Scene::Intersect before Commit()");
  if (!EmbreeCanTrace(ray.origin, ray.direction, max_distance)) return {};
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rayhit;
  rayhit.ray.org_x = float(ray.origin.x());
  rayhit.ray.org_y = float(ray.origin.y());
  rayhit.ray.org_z = float(ray.origin.z());
  rayhit.ray.dir_x = float(ray.direction.x());
  rayhit.ray.dir_y = float(ray.direction.y());
  rayhit.ray.dir_z = float(ray.direction.z());
  rayhit.ray.tnear = 0;
  rayhit.ray.tfar = float(max_distance);
  rayhit.ray.time = 0;
  rayhit.ray.mask = ~0u;
  rayhit.ray.id = 0;
  rayhit.ray.flags = 0;
  rayhit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rayhit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->rtc_scene, &context, &rayhit);
  if (rayhit.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {};
  return impl_->Refine(ray, rayhit);
}

bool Scene::Occluded(const Vec3& origin, const Vec3& direction, double distance) const {
  if (!committed()) throw Error("Scene::Occluded before Commit()");
  if (!EmbreeCanTrace(origin, direction, distance)) return false;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  ray.org_x = float(origin.x());
  ray.org_y = float(origin.y());
  ray.org_z = float(origin.z());
  ray.dir_x = float(direction.x());
  ray.dir_y = float(direction.y());
  ray.dir_z = float(direction.z());
  ray.tnear = 0;
  ray.tfar = float(distance);
  ray.time = 0;
  ray.mask = ~0u;
  ray.id = 0;
  ray.flags = 0;
  rtcOccluded1(impl_->rtc_scene, &context, &ray);
  return ray.tfar < 0;
}

Vec3 Scene::Shade(const Ray& ray, const SurfaceHit& hit, const ShadingOptions& options) const {
  if (hit.object_id < 0) return options.background;
  const Material& material = impl_->objects[hit.object_id].material;
  const Vec3 albedo = material.diffuse.Evaluate(hit.texture);
  const Vec3 to_viewer = -ray.direction;
  Vec3 radiance = albedo.cwiseProduct(impl_->ambient);
  // Occlusion rays start off the surface along the geometric normal, towards the light.
  const Vec3 shadow_origin = hit.point + impl_->ray_epsilon_m * hit.geometric_normal;
  for (const Light& light : impl_->lights) {
    const IncidentLight incident = light.Incident(hit.point);
    const double cos_theta = hit.normal.dot(incident.to_light);
    if (cos_theta <= 0 || incident.to_light.dot(hit.geometric_normal) <= 0) continue;
    if (options.shadows &&
        Occluded(shadow_origin, incident.to_light, incident.distance - 2 * impl_->ray_epsilon_m))
      continue;
    const Vec3 brdf = BlinnPhongBrdf(material, albedo, hit.normal, incident.to_light, to_viewer);
    radiance += cos_theta * brdf.cwiseProduct(incident.irradiance);
  }
  return radiance;
}

RaySample Scene::Trace(const Ray& ray, const ShadingOptions& options) const {
  const SurfaceHit hit = Intersect(ray);
  RaySample sample;
  sample.color = Shade(ray, hit, options);
  if (hit.object_id >= 0) {
    sample.depth_m = hit.distance;
    sample.normal = hit.normal;
    sample.object_id = hit.object_id;
  }
  return sample;
}

}  // namespace rayset::scene

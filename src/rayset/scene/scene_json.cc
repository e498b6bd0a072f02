#include "rayset/scene/scene_json.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/core/limits.h"
#include "rayset/scene/mesh_io.h"
#include "rayset/scene/mesh_placement.h"
#include "rayset/scene/motion.h"

namespace rayset::scene {
namespace {

using nlohmann::json;

// A view of one JSON value with its path in the file ("objects[2].radius"), so that every error
// names the file and the key.
class Node {
 public:
  Node(const json& value, std::string path, const std::string& file)
      : value_(value), path_(std::move(path)), file_(file) {}

  const json& value() const { return value_; }
  const std::string& path() const { return path_; }
  bool Has(const char* key) const { return value_.is_object() && value_.contains(key); }
  Node operator[](const char* key) const {
    Expect(value_.is_object(), "an object");
    CheckInput(value_.contains(key), "scene {}: {}: missing key '{}'", file_, path_, key);
    return Node(value_.at(key), path_ + "." + key, file_);
  }
  Node Element(std::size_t i) const {
    return Node(value_.at(i), fmt::format("{}[{}]", path_, i), file_);
  }
  std::size_t ArraySize() const {
    Expect(value_.is_array(), "an array");
    return value_.size();
  }
  double Number() const {
    Expect(value_.is_number(), "a number");
    return Bounded(value_.get<double>());
  }
  std::string String() const {
    Expect(value_.is_string(), "a string");
    return value_.get<std::string>();
  }
  Vec3 Vector() const {
    Expect(value_.is_array() && value_.size() == 3 && value_[0].is_number() &&
               value_[1].is_number() && value_[2].is_number(),
           "an array of 3 numbers");
    return {Bounded(value_[0].get<double>()), Bounded(value_[1].get<double>()),
            Bounded(value_[2].get<double>())};
  }
  // A colour: three numbers, or one number for grey.
  Vec3 Color() const { return value_.is_number() ? Vec3::Constant(Number()) : Vector(); }
  double NumberOr(const char* key, double fallback) const {
    return Has(key) ? (*this)[key].Number() : fallback;
  }
  // Rethrows an InputError from building an object with this node's path in front.
  [[noreturn]] void Fail(const std::string& why) const {
    throw InputError(fmt::format("scene {}: {}: {}", file_, path_, why));
  }

 private:
  void Expect(bool ok, const char* what) const {
    CheckInput(ok, "scene {}: {}: expected {}", file_, path_, what);
  }
  double Bounded(double number) const {
    CheckInput(std::abs(number) <= kMaxSceneNumber,
               "scene {}: {}: {} lies beyond the limit of ±{:g}", file_, path_, number,
               kMaxSceneNumber);
    return number;
  }

  const json& value_;
  std::string path_;
  const std::string& file_;
};

std::string Resolve(const std::string& base_dir, const std::string& path) {
  const std::filesystem::path p(path);
  return p.is_absolute() ? path : (std::filesystem::path(base_dir) / p).string();
}

Texture ReadTexture(const Node& node, const std::string& base_dir) {
  if (!node.value().is_object()) return Texture::Constant(node.Color());
  const std::string type = node["type"].String();
  if (type == "image")
    return Texture::Image(Srgb8ToLinear(ReadImageRgb(Resolve(base_dir, node["path"].String()))),
                          node.NumberOr("repeat", 1.0));
  const Node colors = node["colors"];
  CheckInput(colors.ArraySize() == 2, "scene texture {}: needs two colours", colors.path());
  const Vec3 a = colors.Element(0).Color(), b = colors.Element(1).Color();
  if (type == "checker") return Texture::Checker(a, b, node["size"].Number());
  if (type == "stripes")
    return Texture::Stripes(a, b, node["period"].Number(),
                            node.Has("axis") ? node["axis"].Vector() : Vec3::UnitX());
  if (type == "noise")
    return Texture::Noise(a, b, node["size"].Number(), int(node.NumberOr("octaves", 4)));
  node["type"].Fail("unknown texture type '" + type +
                    "' (constant colour, checker, stripes, "
                    "noise or image)");
}

Material ReadMaterial(const Node& object, const std::string& base_dir) {
  Material material;
  if (!object.Has("material")) return material;
  const Node node = object["material"];
  if (node.Has("diffuse")) material.diffuse = ReadTexture(node["diffuse"], base_dir);
  if (node.Has("specular")) material.specular = node["specular"].Color();
  material.shininess = node.NumberOr("shininess", material.shininess);
  return material;
}

Mat3 YawRotation(const Node& object) {
  const double yaw_rad = object.NumberOr("yaw_deg", 0) * std::numbers::pi / 180;
  return Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()).toRotationMatrix();
}

// The optional "motion": keys with "time" (s), "translation" (m), "axis" and "angle_deg".
void ReadMotion(const Node& object, Scene* scene) {
  if (!object.Has("motion")) return;
  const Node keys_node = object["motion"];
  std::vector<MotionKey> keys;
  for (std::size_t i = 0; i < keys_node.ArraySize(); ++i) {
    const Node key_node = keys_node.Element(i);
    MotionKey key;
    key.time_s = key_node["time"].Number();
    if (key_node.Has("translation")) key.translation_m = key_node["translation"].Vector();
    if (key_node.Has("axis")) key.axis = key_node["axis"].Vector();
    key.angle_rad = key_node.NumberOr("angle_deg", 0) * std::numbers::pi / 180;
    keys.push_back(key);
  }
  try {
    scene->SetMotion(int(scene->objects().size()) - 1, Motion(std::move(keys)));
  } catch (const InputError& e) {
    keys_node.Fail(e.what());
  }
}

void AddObject(const Node& object, const std::string& base_dir, Scene* scene) {
  const std::string type = object["type"].String();
  const std::string name =
      object.Has("name") ? object["name"].String() : type + " " + object.path();
  const Material material = ReadMaterial(object, base_dir);
  if (type == "sphere") {
    scene->AddSphere({object["center"].Vector(), object["radius"].Number()}, material, name);
  } else if (type == "rectangle") {
    Rectangle rectangle;
    rectangle.corner = object["corner"].Vector();
    rectangle.edge_u = object["edge_u"].Vector();
    rectangle.edge_v = object["edge_v"].Vector();
    scene->AddRectangle(rectangle, material, name);
  } else if (type == "box") {
    Box box;
    box.center = object["center"].Vector();
    box.half_size_m = 0.5 * object["size"].Vector();
    box.world_from_box = YawRotation(object);
    scene->AddBox(box, material, name);
  } else if (type == "mesh") {
    TriangleMesh mesh = LoadMesh(Resolve(base_dir, object["path"].String()));
    MeshPlacement placement;
    if (object.Has("up")) {
      const std::string up = object["up"].String();
      placement.up_axis = up.size() == 1 ? up[0] : '?';
    }
    placement.height_m = object.NumberOr("height", placement.height_m);
    if (object.Has("position")) placement.base_center = object["position"].Vector();
    placement.yaw_deg = object.NumberOr("yaw_deg", 0);
    PlaceMesh(placement, &mesh);
    scene->AddMesh(std::move(mesh), material, name);
  } else {
    object["type"].Fail("unknown object type '" + type + "' (sphere, rectangle, box or mesh)");
  }
  ReadMotion(object, scene);
}

void AddLight(const Node& node, Scene* scene) {
  const std::string type = node["type"].String();
  if (type == "directional") {
    scene->AddLight(Light::Directional(node["direction"].Vector(), node["irradiance"].Color()));
  } else if (type == "point") {
    scene->AddLight(Light::Point(node["position"].Vector(), node["intensity"].Color()));
  } else {
    node["type"].Fail("unknown light type '" + type + "' (directional or point)");
  }
}

}  // namespace

SceneSetup ReadSceneJson(const std::string& path) {
  std::ifstream in(path);
  CheckInput(in.good(), "scene {}: no such file", path);
  json document;
  try {
    document = json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(fmt::format("scene {}: malformed JSON ({})", path, e.what()));
  }
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  const Node root(document, "scene", path);
  SceneSetup setup;
  const Node objects = root["objects"];
  CheckInput(objects.ArraySize() > 0, "scene {}: 'objects' is empty", path);
  // Errors from building an object name the object.
  const auto guarded = [&](const Node& node, const auto& add) {
    try {
      add();
    } catch (const InputError& e) {
      const std::string what = e.what();
      if (what.rfind("scene ", 0) == 0) throw;
      node.Fail(what);
    }
  };
  for (std::size_t i = 0; i < objects.ArraySize(); ++i)
    guarded(objects.Element(i), [&] { AddObject(objects.Element(i), base_dir, &setup.scene); });
  if (root.Has("lights")) {
    const Node lights = root["lights"];
    for (std::size_t i = 0; i < lights.ArraySize(); ++i)
      guarded(lights.Element(i), [&] { AddLight(lights.Element(i), &setup.scene); });
  }
  if (root.Has("ambient"))
    guarded(root["ambient"], [&] { setup.scene.SetAmbient(root["ambient"].Color()); });
  setup.scene.Commit();
  const Bounds3 bounds = setup.scene.bounds();
  setup.view_target = bounds.center();
  setup.view_distance_m = 1.5 + 2.5 * bounds.sizes().maxCoeff();
  if (root.Has("view")) {
    const Node view = root["view"];
    if (view.Has("target")) setup.view_target = view["target"].Vector();
    setup.view_distance_m = view.NumberOr("distance", setup.view_distance_m);
    CheckInput(setup.view_distance_m > 0, "scene {}: view.distance {} must be positive", path,
               setup.view_distance_m);
  }
  setup.description = "scene " + path;
  return setup;
}

}  // namespace rayset::scene

#include "rayset/core/io/transforms.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/atomic_file.h"
#include "rayset/core/limits.h"

namespace rayset {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Reads the intrinsics keys present in `node` over `base` (top level, then per frame).
Intrinsics ReadIntrinsics(const json& node, Intrinsics base, const std::string& where) {
  auto number = [&](const char* key, auto& value) {
    if (!node.contains(key)) return;
    CheckInput(node[key].is_number(), "{}: '{}' must be a number", where, key);
    value = node[key].get<std::remove_reference_t<decltype(value)>>();
  };
  // Read as a double first: a size too large for an int is reported, not wrapped.
  auto side = [&](const char* key, int& value) {
    if (!node.contains(key)) return;
    const double side = node[key].is_number() ? node[key].get<double>() : 0;
    CheckInput(side >= 1 && side <= kMaxImageSide && side == std::floor(side),
               "{}: '{}' must be a whole number of pixels in [1, {}]", where, key, kMaxImageSide);
    value = int(side);
  };
  side("w", base.width);
  side("h", base.height);
  const bool has_cx = node.contains("cx"), has_cy = node.contains("cy");
  number("fl_x", base.fx);
  number("fl_y", base.fy);
  number("cx", base.cx);
  number("cy", base.cy);
  // instant-ngp files may give field-of-view angles instead of focal lengths.
  if (!node.contains("fl_x") && node.contains("camera_angle_x")) {
    CheckInput(node["camera_angle_x"].is_number(), "{}: 'camera_angle_x' must be a number", where);
    base.fx = 0.5 * base.width / std::tan(0.5 * node["camera_angle_x"].get<double>());
  }
  if (!node.contains("fl_y") && node.contains("camera_angle_y")) {
    CheckInput(node["camera_angle_y"].is_number(), "{}: 'camera_angle_y' must be a number", where);
    base.fy = 0.5 * base.height / std::tan(0.5 * node["camera_angle_y"].get<double>());
  }
  const bool gives_fx = node.contains("fl_x") || node.contains("camera_angle_x");
  if (gives_fx && !node.contains("fl_y") && !node.contains("camera_angle_y")) base.fy = base.fx;
  if (node.contains("w") && !has_cx) base.cx = 0.5 * base.width;
  if (node.contains("h") && !has_cy) base.cy = 0.5 * base.height;
  number("k1", base.k1);
  number("k2", base.k2);
  number("p1", base.p1);
  number("p2", base.p2);
  return base;
}

Vec3 ReadVec3(const json& node, const char* key, const std::string& where) {
  CheckInput(node.contains(key) && node[key].is_array() && node[key].size() == 3,
             "{}: '{}' must be an array of 3 numbers", where, key);
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    CheckInput(node[key][i].is_number(), "{}: '{}' must be an array of 3 numbers", where, key);
    v[i] = node[key][i].get<double>();
  }
  return v;
}

FieldSurfaceSpec ReadFieldSpec(const json& block, const std::string& where) {
  CheckInput(block.is_object(), "{}: 'rayset' must be an object", where);
  FieldSurfaceSpec spec;
  const std::string surface = block.value("surface", std::string("plane"));
  if (surface == "plane") {
    spec.kind = FieldSurfaceSpec::Kind::kPlane;
    return spec;
  }
  CheckInput(surface == "cylinder", "{}: unknown camera-field surface '{}' (plane or cylinder)",
             where, surface);
  spec.kind = FieldSurfaceSpec::Kind::kCylinder;
  spec.axis_point = ReadVec3(block, "axis_point", where);
  spec.axis_direction = ReadVec3(block, "axis_direction", where);
  CheckInput(spec.axis_direction.norm() > 0, "{}: 'axis_direction' is zero", where);
  spec.axis_direction.normalize();
  CheckInput(
      block.contains("radius") && block["radius"].is_number() && block["radius"].get<double>() > 0,
      "{}: cylinder 'radius' must be a positive number", where);
  spec.radius = block["radius"].get<double>();
  const std::string facing = block.value("facing", std::string("inward"));
  CheckInput(facing == "inward" || facing == "outward",
             "{}: 'facing' must be inward or outward, not '{}'", where, facing);
  spec.facing_inward = facing == "inward";
  return spec;
}

Mat4 ReadMatrix(const json& node, const std::string& where) {
  CheckInput(node.is_array() && (node.size() == 4 || node.size() == 3),
             "{}: 'transform_matrix' must be 4 rows of 4 numbers", where);
  Mat4 m = Mat4::Identity();
  for (std::size_t r = 0; r < node.size(); ++r) {
    CheckInput(node[r].is_array() && node[r].size() == 4,
               "{}: 'transform_matrix' must be 4 rows of 4 numbers", where);
    for (int c = 0; c < 4; ++c) {
      CheckInput(node[r][c].is_number(), "{}: 'transform_matrix' has a non-number", where);
      m(int(r), c) = node[r][c].get<double>();
    }
  }
  return m;
}

// The directory a file's relative paths are relative to ("." for a bare file name).
std::string BaseDirOf(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  return dir.empty() ? std::string(".") : dir.string();
}

std::string Resolve(const std::string& base_dir, const std::string& relative) {
  const fs::path p(relative);
  return p.is_absolute() ? p.string() : (fs::path(base_dir) / p).lexically_normal().string();
}

std::string Relativize(const std::string& base_dir, const std::string& path) {
  if (path.empty()) return path;
  const fs::path relative = fs::path(path).lexically_proximate(base_dir);
  const std::string text = relative.string();
  return text.rfind("..", 0) == 0 ? fs::absolute(path).string() : text;
}

// The intrinsics as transforms.json keys; with `base`, only the keys whose values differ.
json IntrinsicsKeys(const Intrinsics& k, const Intrinsics* base) {
  const std::pair<const char*, double Intrinsics::*> keys[] = {
      {"fl_x", &Intrinsics::fx}, {"fl_y", &Intrinsics::fy}, {"cx", &Intrinsics::cx},
      {"cy", &Intrinsics::cy},   {"k1", &Intrinsics::k1},   {"k2", &Intrinsics::k2},
      {"p1", &Intrinsics::p1},   {"p2", &Intrinsics::p2}};
  json out = json::object();
  if (base == nullptr || k.width != base->width) out["w"] = k.width;
  if (base == nullptr || k.height != base->height) out["h"] = k.height;
  for (const auto& [key, member] : keys)
    if (base == nullptr || k.*member != base->*member) out[key] = k.*member;
  return out;
}

}  // namespace

CameraSet ReadTransforms(const std::string& path, const Intrinsics* fallback) {
  CheckInput(fs::is_regular_file(path), "{}: no such file", path);
  std::ifstream file(path);
  json root;
  try {
    root = json::parse(file);
  } catch (const json::parse_error& e) {
    throw InputError(fmt::format("{}: malformed JSON (byte {})", path, e.byte));
  } catch (const json::exception& e) {  // a number beyond double's range ("1e999")
    throw InputError(fmt::format("{}: malformed JSON ({})", path, e.what()));
  }
  CheckInput(root.is_object(), "{}: top level must be an object", path);
  CheckInput(root.contains("frames") && root["frames"].is_array() && !root["frames"].empty(),
             "{}: no 'frames' array", path);

  CameraSet set;
  set.base_dir = BaseDirOf(path);
  set.intrinsics = ReadIntrinsics(root, fallback ? *fallback : Intrinsics{}, path);
  if (root.contains("camera_model")) {
    const std::string model =
        root["camera_model"].is_string() ? root["camera_model"].get<std::string>() : "";
    CheckInput(model == "OPENCV" || model == "PINHOLE" || model == "SIMPLE_PINHOLE",
               "{}: camera_model '{}' is not supported (OPENCV, PINHOLE)", path, model);
  }
  if (root.contains("rayset")) set.field = ReadFieldSpec(root["rayset"], path);

  for (std::size_t i = 0; i < root["frames"].size(); ++i) {
    const json& node = root["frames"][i];
    const std::string where = fmt::format("{}: frame {}", path, i);
    CheckInput(node.is_object(), "{}: must be an object", where);
    CameraFrame frame;
    if (node.contains("file_path")) {
      CheckInput(node["file_path"].is_string(), "{}: 'file_path' must be a string", where);
      frame.file_path = node["file_path"].get<std::string>();
      frame.image_path = Resolve(set.base_dir, frame.file_path);
    }
    if (node.contains("mask_path")) {
      CheckInput(node["mask_path"].is_string(), "{}: 'mask_path' must be a string", where);
      frame.mask_path = Resolve(set.base_dir, node["mask_path"].get<std::string>());
    }
    if (node.contains("time")) {
      CheckInput(node["time"].is_number() && std::isfinite(node["time"].get<double>()),
                 "{}: 'time' must be a number of seconds", where);
      frame.time_s = node["time"].get<double>();
    }
    CheckInput(node.contains("transform_matrix"), "{}: no 'transform_matrix'", where);
    const Intrinsics intrinsics = ReadIntrinsics(node, set.intrinsics, where);
    try {
      intrinsics.Check();
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
    frame.camera = PinholeCamera(
        intrinsics, WorldFromCamCvFromGl(ReadMatrix(node["transform_matrix"], where), where));
    if (node.contains("rayset")) {
      const json& block = node["rayset"];
      CheckInput(block.is_object(), "{}: 'rayset' must be an object", where);
      if (block.contains("grid")) {
        const json& grid = block["grid"];
        CheckInput(grid.is_array() && grid.size() == 2 && grid[0].is_number_integer() &&
                       grid[1].is_number_integer(),
                   "{}: 'grid' must be [col, row] integers", where);
        frame.grid = std::array<int, 2>{grid[0].get<int>(), grid[1].get<int>()};
      }
      if (block.contains("disparity")) {
        CheckInput(block["disparity"].is_string(), "{}: 'disparity' must be a path", where);
        frame.disparity_path = Resolve(set.base_dir, block["disparity"].get<std::string>());
      }
    }
    set.frames.push_back(std::move(frame));
  }
  return set;
}

void WriteTransforms(const std::string& path, const CameraSet& set) {
  CheckInput(!set.frames.empty(), "{}: a camera set needs at least one frame", path);
  const std::string base_dir = BaseDirOf(path);
  json root = IntrinsicsKeys(set.intrinsics, nullptr);
  root["camera_model"] = set.intrinsics.has_distortion() ? "OPENCV" : "PINHOLE";
  if (set.field) {
    json block = {{"type", "camera_field"}};
    if (set.field->kind == FieldSurfaceSpec::Kind::kPlane) {
      block["surface"] = "plane";
    } else {
      const Vec3& p = set.field->axis_point;
      const Vec3& d = set.field->axis_direction;
      block["surface"] = "cylinder";
      block["axis_point"] = {p.x(), p.y(), p.z()};
      block["axis_direction"] = {d.x(), d.y(), d.z()};
      block["radius"] = set.field->radius;
      block["facing"] = set.field->facing_inward ? "inward" : "outward";
    }
    root["rayset"] = block;
  }
  json frames = json::array();
  for (const CameraFrame& frame : set.frames) {
    json node = IntrinsicsKeys(frame.camera.intrinsics(), &set.intrinsics);
    if (!frame.image_path.empty())
      node["file_path"] = Relativize(base_dir, frame.image_path);
    else if (!frame.file_path.empty())
      node["file_path"] = frame.file_path;
    if (!frame.mask_path.empty()) node["mask_path"] = Relativize(base_dir, frame.mask_path);
    if (frame.time_s) node["time"] = *frame.time_s;
    const Mat4 gl = WorldFromCamGlFromCv(frame.camera.world_from_cam());
    json matrix = json::array();
    for (int r = 0; r < 4; ++r) matrix.push_back({gl(r, 0), gl(r, 1), gl(r, 2), gl(r, 3)});
    node["transform_matrix"] = matrix;
    json block = json::object();
    if (frame.grid) block["grid"] = {(*frame.grid)[0], (*frame.grid)[1]};
    if (!frame.disparity_path.empty())
      block["disparity"] = Relativize(base_dir, frame.disparity_path);
    if (!block.empty()) node["rayset"] = block;
    frames.push_back(node);
  }
  root["frames"] = frames;
  WriteFileAtomically(path, root.dump(2) + '\n');
}

}  // namespace rayset

#include "rayset/capture/rig_files.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/atomic_file.h"
#include "rayset/core/limits.h"

namespace rayset::capture {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

json GridJson(const RigCamera& camera) { return json::array({camera.grid[0], camera.grid[1]}); }

// The file's `cameras` array, checked against the rig's cells; entry i belongs to rig camera i.
std::vector<json> ReadCameras(const std::string& path, const Rig& rig) {
  std::ifstream file(path);
  CheckInput(file.good(), "{}: cannot open", path);
  json root;
  try {
    root = json::parse(file);
  } catch (const json::exception& e) {  // parse_error, or a number beyond double ("1e999")
    throw InputError(fmt::format("{}: malformed JSON ({})", path, e.what()));
  }
  CheckInput(root.is_object() && root.contains("cameras") && root["cameras"].is_array(),
             "{}: missing 'cameras' (an array)", path);
  std::vector<json> by_camera(rig.cameras.size());
  for (const json& node : root["cameras"]) {
    CheckInput(node.is_object() && node.contains("grid") && node["grid"].is_array() &&
                   node["grid"].size() == 2 && node["grid"][0].is_number_integer() &&
                   node["grid"][1].is_number_integer(),
               "{}: every camera needs a 'grid' [column, row]", path);
    const int index = rig.CameraAt(node["grid"][0].get<int>(), node["grid"][1].get<int>());
    CheckInput(index >= 0, "{}: grid {} is not a cell of the rig {}", path, node["grid"].dump(),
               rig.path);
    by_camera[index] = node;
  }
  for (std::size_t i = 0; i < rig.cameras.size(); ++i)
    CheckInput(!by_camera[i].is_null(), "{}: no entry for {} of the rig {}", path,
               rig.cameras[i].Name(), rig.path);
  return by_camera;
}

double Number(const json& node, const char* key, const std::string& path) {
  CheckInput(node.contains(key) && node[key].is_number() && std::isfinite(node[key].get<double>()),
             "{}: grid {}: '{}' must be a finite number", path, node["grid"].dump(), key);
  return node[key].get<double>();
}

// An image side, checked before it is converted to int.
int Side(const json& node, const char* key, const std::string& path) {
  const double side = Number(node, key, path);
  CheckInput(side >= 1 && side <= kMaxImageSide && side == std::floor(side),
             "{}: grid {}: '{}' must be a whole number of pixels in [1, {}]", path,
             node["grid"].dump(), key, kMaxImageSide);
  return int(side);
}

std::string Method(const std::string& path) {
  std::ifstream file(path);
  const json root = json::parse(file, nullptr, false);
  return root.is_object() && root.contains("method") && root["method"].is_string()
             ? root["method"].get<std::string>()
             : "";
}

}  // namespace

void WriteTextFile(const std::string& path, const std::string& text) {
  std::ifstream existing(path, std::ios::binary);
  if (existing) {
    const std::string earlier((std::istreambuf_iterator<char>(existing)), {});
    if (earlier == text) return;
  }
  WriteFileAtomically(path, text);
}

void WriteRigCalibration(const std::string& path, const Rig& rig, const RigCalibration& calib) {
  json cameras = json::array();
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    const Intrinsics& k = calib.intrinsics[i];
    cameras.push_back({{"grid", GridJson(rig.cameras[i])},
                       {"w", k.width},
                       {"h", k.height},
                       {"fl_x", k.fx},
                       {"fl_y", k.fy},
                       {"cx", k.cx},
                       {"cy", k.cy},
                       {"k1", k.k1},
                       {"k2", k.k2},
                       {"p1", k.p1},
                       {"p2", k.p2},
                       {"rms_px", calib.rms_px[i]}});
  }
  WriteTextFile(path, json({{"cameras", cameras}}).dump(2) + "\n");
}

RigCalibration ReadRigCalibration(const std::string& path, const Rig& rig) {
  RigCalibration calib;
  for (const json& node : ReadCameras(path, rig)) {
    Intrinsics k;
    k.width = Side(node, "w", path);
    k.height = Side(node, "h", path);
    k.fx = Number(node, "fl_x", path);
    k.fy = Number(node, "fl_y", path);
    k.cx = Number(node, "cx", path);
    k.cy = Number(node, "cy", path);
    k.k1 = Number(node, "k1", path);
    k.k2 = Number(node, "k2", path);
    k.p1 = Number(node, "p1", path);
    k.p2 = Number(node, "p2", path);
    try {
      k.Check();
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: grid {}: {}", path, node["grid"].dump(), e.what()));
    }
    calib.intrinsics.push_back(k);
    calib.rms_px.push_back(node.contains("rms_px") ? Number(node, "rms_px", path) : 0.0);
  }
  return calib;
}

void WriteRigSync(const std::string& path, const Rig& rig, const RigSync& sync) {
  json cameras = json::array();
  for (std::size_t i = 0; i < rig.cameras.size(); ++i)
    cameras.push_back({{"grid", GridJson(rig.cameras[i])}, {"offset_s", sync.offset_s[i]}});
  WriteTextFile(path, json({{"method", sync.method}, {"cameras", cameras}}).dump(2) + "\n");
}

RigSync ReadRigSync(const std::string& path, const Rig& rig) {
  RigSync sync;
  for (const json& node : ReadCameras(path, rig))
    sync.offset_s.push_back(Number(node, "offset_s", path));
  sync.method = Method(path);
  return sync;
}

void WriteRigRectification(const std::string& path, const Rig& rig, const RigRectification& rect) {
  json cameras = json::array();
  for (std::size_t i = 0; i < rig.cameras.size(); ++i) {
    json rows = json::array();
    for (int r = 0; r < 3; ++r)
      rows.push_back(
          {rect.rig_from_cam[i](r, 0), rect.rig_from_cam[i](r, 1), rect.rig_from_cam[i](r, 2)});
    cameras.push_back({{"grid", GridJson(rig.cameras[i])}, {"rotation", rows}});
  }
  WriteTextFile(path, json({{"method", rect.method}, {"cameras", cameras}}).dump(2) + "\n");
}

RigRectification ReadRigRectification(const std::string& path, const Rig& rig) {
  RigRectification rect;
  for (const json& node : ReadCameras(path, rig)) {
    const auto found = node.find("rotation");
    CheckInput(found != node.end() && found->is_array() && found->size() == 3,
               "{}: grid {}: 'rotation' must be a 3x3 matrix", path, node["grid"].dump());
    const json& m = *found;
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i) {
      CheckInput(m[i].is_array() && m[i].size() == 3,
                 "{}: grid {}: 'rotation' must be a 3x3 matrix", path, node["grid"].dump());
      for (int j = 0; j < 3; ++j) {
        CheckInput(m[i][j].is_number(), "{}: grid {}: 'rotation' has a non-number", path,
                   node["grid"].dump());
        r(i, j) = m[i][j].get<double>();
      }
    }
    CheckInput((r * r.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
                   std::abs(r.determinant() - 1) < 1e-6,
               "{}: grid {}: 'rotation' is not a rotation matrix", path, node["grid"].dump());
    rect.rig_from_cam.push_back(r);
  }
  rect.method = Method(path);
  return rect;
}

}  // namespace rayset::capture

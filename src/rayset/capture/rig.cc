#include "rayset/capture/rig.h"

#include <glob.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"

namespace rayset::capture {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

std::string Resolve(const std::string& base_dir, const std::string& relative) {
  const fs::path p(relative);
  return p.is_absolute() ? p.string() : (fs::path(base_dir) / p).lexically_normal().string();
}

double ReadPositive(const json& node, const char* key, const std::string& where) {
  CheckInput(node.contains(key), "{}: missing '{}'", where, key);
  CheckInput(node[key].is_number(), "{}: '{}' must be a number", where, key);
  const double value = node[key].get<double>();
  CheckInput(std::isfinite(value) && value > 0, "{}: '{}' is {}, it must be > 0", where, key,
             value);
  return value;
}

std::array<int, 2> ReadIntPair(const json& node, const char* key, const std::string& where) {
  CheckInput(node.contains(key), "{}: missing '{}'", where, key);
  const json& v = node[key];
  CheckInput(v.is_array() && v.size() == 2 && v[0].is_number_integer() && v[1].is_number_integer(),
             "{}: '{}' must be two integers [a, b]", where, key);
  return {v[0].get<int>(), v[1].get<int>()};
}

std::string ReadString(const json& node, const char* key, const std::string& where) {
  CheckInput(node[key].is_string(), "{}: '{}' must be a string", where, key);
  return node[key].get<std::string>();
}

BoardSpec ReadBoard(const json& node, const std::string& base_dir, const std::string& where) {
  CheckInput(node.is_object(), "{}: 'calibration' must be an object", where);
  BoardSpec board;
  CheckInput(node.contains("images"), "{}: missing 'images' (a glob of board images)", where);
  board.images_glob = Resolve(base_dir, ReadString(node, "images", where));
  board.images = GlobSorted(board.images_glob, where + ": calibration 'images'");
  board.inner_corners = ReadIntPair(node, "board_inner_corners", where);
  CheckInput(board.inner_corners[0] >= 2 && board.inner_corners[1] >= 2,
             "{}: 'board_inner_corners' is [{}, {}], each must be >= 2", where,
             board.inner_corners[0], board.inner_corners[1]);
  board.square_m = ReadPositive(node, "square", where);
  return board;
}

// Intrinsics given with the transforms.json keys; the size comes from the frames later.
std::optional<Intrinsics> ReadGivenIntrinsics(const json& node, const std::string& where) {
  if (!node.contains("fl_x") && !node.contains("fl_y")) return std::nullopt;
  Intrinsics k;
  k.fx = ReadPositive(node, "fl_x", where);
  k.fy = ReadPositive(node, "fl_y", where);
  const std::pair<const char*, double Intrinsics::*> keys[] = {
      {"cx", &Intrinsics::cx}, {"cy", &Intrinsics::cy}, {"k1", &Intrinsics::k1},
      {"k2", &Intrinsics::k2}, {"p1", &Intrinsics::p1}, {"p2", &Intrinsics::p2}};
  for (const auto& [key, member] : keys) {
    const bool required = key[0] == 'c';
    if (!node.contains(key)) {
      CheckInput(!required, "{}: 'fl_x' is given but '{}' is missing", where, key);
      continue;
    }
    CheckInput(node[key].is_number() && std::isfinite(node[key].get<double>()),
               "{}: '{}' must be a finite number", where, key);
    k.*member = node[key].get<double>();
  }
  return k;
}

Interlacing ReadInterlacing(const json& root, const std::string& where) {
  if (!root.contains("interlaced") || root["interlaced"].is_null())
    return Interlacing::kProgressive;
  const json& v = root["interlaced"];
  if (v.is_boolean() && !v.get<bool>()) return Interlacing::kProgressive;
  CheckInput(v.is_string(),
             "{}: 'interlaced' must be \"top-first\", \"bottom-first\" or \"progressive\"", where);
  const std::string s = v.get<std::string>();
  if (s == "top-first") return Interlacing::kTopFirst;
  if (s == "bottom-first") return Interlacing::kBottomFirst;
  CheckInput(s == "progressive",
             "{}: 'interlaced' is \"{}\", it must be \"top-first\", \"bottom-first\" or "
             "\"progressive\"",
             where, s);
  return Interlacing::kProgressive;
}

}  // namespace

std::vector<std::string> GlobSorted(const std::string& pattern, const std::string& what) {
  glob_t matches{};
  const int status = glob(pattern.c_str(), 0, nullptr, &matches);
  std::vector<std::string> files;
  if (status == 0)
    for (std::size_t i = 0; i < matches.gl_pathc; ++i) files.emplace_back(matches.gl_pathv[i]);
  globfree(&matches);
  std::erase_if(files, [](const std::string& f) { return !fs::is_regular_file(f); });
  std::sort(files.begin(), files.end());
  CheckInput(!files.empty(), "{}: '{}' matches no file", what, pattern);
  return files;
}

std::string RigCamera::Name() const { return fmt::format("camera [{}, {}]", grid[0], grid[1]); }

int Rig::CameraAt(int col, int row) const {
  for (std::size_t i = 0; i < cameras.size(); ++i)
    if (cameras[i].grid[0] == col && cameras[i].grid[1] == row) return int(i);
  return -1;
}

Rig ReadRig(const std::string& path) {
  std::ifstream file(path);
  CheckInput(file.good(), "{}: cannot open the rig file", path);
  json root;
  try {
    root = json::parse(file);
  } catch (const json::exception& e) {  // parse_error, or a number beyond double ("1e999")
    throw InputError(fmt::format("{}: malformed JSON ({})", path, e.what()));
  }
  CheckInput(root.is_object(), "{}: a rig file holds a JSON object", path);
  const std::string base_dir = fs::path(path).parent_path().string();

  Rig rig;
  rig.path = path;
  rig.fps = ReadPositive(root, "fps", path);
  CheckInput(root.contains("spacing"), "{}: missing 'spacing' ([column, row] metres)", path);
  const json& spacing = root["spacing"];
  CheckInput(
      spacing.is_array() && spacing.size() == 2 && spacing[0].is_number() && spacing[1].is_number(),
      "{}: 'spacing' must be two numbers [column, row] in metres", path);
  for (int a = 0; a < 2; ++a) {
    rig.spacing_m[a] = spacing[a].get<double>();
    CheckInput(std::isfinite(rig.spacing_m[a]) && rig.spacing_m[a] > 0,
               "{}: 'spacing' [{}, {}] must be > 0", path, spacing[0].dump(), spacing[1].dump());
  }
  rig.interlacing = ReadInterlacing(root, path);
  if (root.contains("calibration"))
    rig.calibration = ReadBoard(root["calibration"], base_dir, path);

  CheckInput(root.contains("cameras") && root["cameras"].is_array(),
             "{}: missing 'cameras' (an array)", path);
  const json& cameras = root["cameras"];
  CheckInput(cameras.size() >= 2, "{}: a rig needs at least 2 cameras, it has {}", path,
             cameras.size());
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const json& node = cameras[i];
    const std::string where = fmt::format("{}: cameras[{}]", path, i);
    CheckInput(node.is_object(), "{} must be an object", where);
    RigCamera camera;
    camera.grid = ReadIntPair(node, "grid", where);
    CheckInput(camera.grid[0] >= 0 && camera.grid[1] >= 0, "{}: 'grid' [{}, {}] must be >= [0, 0]",
               where, camera.grid[0], camera.grid[1]);
    const bool video = node.contains("video"), images = node.contains("images");
    CheckInput(video != images, "{}: give exactly one of 'video' and 'images'", where);
    if (video) {
      camera.video = Resolve(base_dir, ReadString(node, "video", where));
      CheckInput(fs::is_regular_file(camera.video), "{}: video {} does not exist", where,
                 camera.video);
    } else {
      camera.images_glob = Resolve(base_dir, ReadString(node, "images", where));
    }
    if (node.contains("calibration"))
      camera.calibration = ReadBoard(node["calibration"], base_dir, where);
    camera.intrinsics = ReadGivenIntrinsics(node, where);
    CheckInput(camera.calibration || camera.intrinsics || rig.calibration,
               "{}: no calibration: give the rig or the camera a 'calibration' block, or the "
               "camera's fl_x fl_y cx cy",
               where);
    rig.cameras.push_back(camera);
  }

  for (const RigCamera& c : rig.cameras) {
    rig.cols = std::max(rig.cols, c.grid[0] + 1);
    rig.rows = std::max(rig.rows, c.grid[1] + 1);
  }
  std::sort(rig.cameras.begin(), rig.cameras.end(), [](const RigCamera& a, const RigCamera& b) {
    return std::pair(a.grid[1], a.grid[0]) < std::pair(b.grid[1], b.grid[0]);
  });
  for (std::size_t i = 1; i < rig.cameras.size(); ++i)
    CheckInput(rig.cameras[i].grid != rig.cameras[i - 1].grid,
               "{}: two cameras sit at grid [{}, {}]", path, rig.cameras[i].grid[0],
               rig.cameras[i].grid[1]);
  CheckInput(int(rig.cameras.size()) == rig.cols * rig.rows,
             "{}: not a grid: {} cameras do not fill the {}x{} grid their cells span", path,
             rig.cameras.size(), rig.cols, rig.rows);
  return rig;
}

}  // namespace rayset::capture

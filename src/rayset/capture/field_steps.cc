#include "rayset/capture/field_steps.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/atomic_file.h"

namespace rayset::capture {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

double FiniteNumber(const json& node, const char* key, const std::string& path) {
  CheckInput(node.is_object() && node.contains(key) && node[key].is_number() &&
                 std::isfinite(node[key].get<double>()),
             "{}: '{}' must be a finite number", path, key);
  return node[key].get<double>();
}

}  // namespace

void WriteFieldSteps(const std::string& path, const FieldSteps& steps) {
  const fs::path base = fs::path(path).parent_path();
  json list = json::array();
  for (const FieldStep& step : steps.steps)
    list.push_back({{"step", step.step},
                    {"time_s", step.time_s},
                    {"transforms", fs::path(step.transforms).lexically_relative(base).string()},
                    {"pictures", step.pictures}});
  WriteFileAtomically(
      path, json({{"fps", steps.fps}, {"begin_s", steps.begin_s}, {"steps", list}}).dump(2) + "\n");
}

FieldSteps ReadFieldSteps(const std::string& path) {
  std::ifstream file(path);
  CheckInput(file.good(), "{}: cannot open (run `rayset video field` first)", path);
  json root;
  try {
    root = json::parse(file);
  } catch (const json::exception& e) {  // parse_error, or a number beyond double ("1e999")
    throw InputError(fmt::format("{}: malformed JSON ({})", path, e.what()));
  }
  FieldSteps steps;
  steps.fps = FiniteNumber(root, "fps", path);
  steps.begin_s = FiniteNumber(root, "begin_s", path);
  CheckInput(steps.fps > 0, "{}: fps {} must be positive", path, steps.fps);
  CheckInput(root.contains("steps") && root["steps"].is_array() && !root["steps"].empty(),
             "{}: 'steps' must be a non-empty array", path);
  const fs::path base = fs::path(path).parent_path();
  for (const json& node : root["steps"]) {
    FieldStep step;
    step.step = int(steps.steps.size());
    CheckInput(node.is_object() && node.contains("step") && node["step"].is_number_integer() &&
                   node["step"].get<int>() == step.step,
               "{}: step {} is missing or out of order", path, step.step);
    step.time_s = FiniteNumber(node, "time_s", path);
    CheckInput(std::abs(step.time_s - (steps.begin_s + step.step / steps.fps)) < 1e-6,
               "{}: step {} is at {} s, not at begin_s + step / fps", path, step.step, step.time_s);
    CheckInput(node.contains("transforms") && node["transforms"].is_string(),
               "{}: step {} has no 'transforms'", path, step.step);
    step.transforms = (base / node["transforms"].get<std::string>()).lexically_normal().string();
    if (node.contains("pictures") && node["pictures"].is_array())
      for (const json& picture : node["pictures"])
        if (picture.is_number_integer()) step.pictures.push_back(picture.get<int>());
    steps.steps.push_back(std::move(step));
  }
  return steps;
}

}  // namespace rayset::capture

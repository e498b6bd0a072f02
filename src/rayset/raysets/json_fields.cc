#include "rayset/raysets/json_fields.h"

#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/limits.h"

namespace rayset::raysets {

nlohmann::json Vec3ToJson(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

Vec3 ReadVec3(const nlohmann::json& json, const char* key, const std::string& what) {
  CheckInput(json.is_object() && json.contains(key), "{}: missing field '{}'", what, key);
  const nlohmann::json& value = json.at(key);
  CheckInput(value.is_array() && value.size() == 3, "{}: field '{}' must be an array of 3 numbers",
             what, key);
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    CheckInput(value[i].is_number(), "{}: field '{}' must be an array of 3 numbers", what, key);
    v[i] = value[i].get<double>();
  }
  CheckInput(v.allFinite(), "{}: field '{}' must be finite", what, key);
  return v;
}

double ReadNumber(const nlohmann::json& json, const char* key, const std::string& what) {
  CheckInput(json.is_object() && json.contains(key), "{}: missing field '{}'", what, key);
  CheckInput(json.at(key).is_number(), "{}: field '{}' must be a number", what, key);
  const double value = json.at(key).get<double>();
  CheckInput(std::isfinite(value), "{}: field '{}' must be finite", what, key);
  return value;
}

const nlohmann::json& ReadObject(const nlohmann::json& json, const char* key,
                                 const std::string& what) {
  CheckInput(json.is_object() && json.contains(key), "{}: missing field '{}'", what, key);
  CheckInput(json.at(key).is_object(), "{}: field '{}' must be an object", what, key);
  return json.at(key);
}

nlohmann::json LatticeToJson(const Lattice& lattice) {
  nlohmann::json axes = nlohmann::json::array();
  for (const LatticeAxis& axis : lattice.axes())
    axes.push_back({{"name", axis.name},
                    {"count", axis.count},
                    {"first", axis.first},
                    {"step", axis.step},
                    {"periodic", axis.periodic}});
  return {{"axes", axes}};
}

Lattice ReadLattice(const nlohmann::json& json, int dimension, const std::string& what) {
  const nlohmann::json& lattice = ReadObject(json, "lattice", what);
  CheckInput(lattice.contains("axes") && lattice.at("axes").is_array(),
             "{}: lattice must have an array 'axes'", what);
  const nlohmann::json& axes_json = lattice.at("axes");
  CheckInput(int(axes_json.size()) == dimension, "{}: lattice has {} axes, expected {}", what,
             axes_json.size(), dimension);
  std::vector<LatticeAxis> axes;
  double num_samples = 1;
  for (const nlohmann::json& a : axes_json) {
    const std::string axis_what = what + " lattice axis";
    CheckInput(a.is_object() && a.contains("name") && a.at("name").is_string(),
               "{}: needs a string 'name'", axis_what);
    CheckInput(a.contains("count") && a.at("count").is_number_integer(),
               "{}: needs an integer 'count'", axis_what);
    CheckInput(!a.contains("periodic") || a.at("periodic").is_boolean(),
               "{}: 'periodic' must be true or false", axis_what);
    LatticeAxis axis;
    axis.name = a.at("name").get<std::string>();
    const std::int64_t count = a.at("count").get<std::int64_t>();
    CheckInput(count > 0 && count <= (std::int64_t(1) << 31) - 1,
               "{}: '{}' count {} must be in [1, 2^31)", axis_what, axis.name, count);
    axis.count = int(count);
    axis.first = ReadNumber(a, "first", axis_what);
    axis.step = ReadNumber(a, "step", axis_what);
    axis.periodic = a.value("periodic", false);
    axes.push_back(axis);
    num_samples *= double(count);
  }
  CheckInput(num_samples <= double(kMaxLatticeSamples),
             "{}: lattice has {:.4g} samples, more than 2^40", what, num_samples);
  return Lattice(std::move(axes));
}

}  // namespace rayset::raysets

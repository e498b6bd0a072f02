#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "rayset/core/lattice.h"
#include "rayset/core/ray.h"

namespace rayset::raysets {

// Reading and writing the fields of a rayset's ToJson(). The readers throw InputError naming
// `what` (the rayset type) and the key when a field is missing or of the wrong kind.

nlohmann::json Vec3ToJson(const Vec3& v);
Vec3 ReadVec3(const nlohmann::json& json, const char* key, const std::string& what);
// A finite number.
double ReadNumber(const nlohmann::json& json, const char* key, const std::string& what);
// A JSON object (for nested fields such as a plane or a path).
const nlohmann::json& ReadObject(const nlohmann::json& json, const char* key,
                                 const std::string& what);

// {"axes": [{"name", "count", "first", "step", "periodic"}, …]}.
nlohmann::json LatticeToJson(const Lattice& lattice);
// Reads json["lattice"] and checks that it has `dimension` axes.
Lattice ReadLattice(const nlohmann::json& json, int dimension, const std::string& what);

}  // namespace rayset::raysets

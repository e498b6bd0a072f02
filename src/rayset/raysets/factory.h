#pragma once

#include <memory>

#include <nlohmann/json_fwd.hpp>

#include "rayset/core/rayset.h"

namespace rayset::raysets {

// Rebuilds any rayset of this folder (those of chapter 3, the OCCM, the spiral texture and the
// camera field) from its ToJson(), dispatching on "type". Throws
// InputError for an unknown type or missing, ill-typed or invalid fields.
std::unique_ptr<Rayset> FromJson(const nlohmann::json& json);

}  // namespace rayset::raysets

#pragma once

#include <string>

#include "rayset/scene/scene_setup.h"

namespace rayset::scene {

// Reads a scene description (JSON; the format is in docs/scene.md): lights, ambient light,
// an optional view, and objects (sphere, rectangle, box, mesh) each with a material. Relative
// paths (meshes, image textures) resolve from the file's folder. Throws InputError naming the
// file and the offending key for a missing file, malformed JSON, or invalid values.
SceneSetup ReadSceneJson(const std::string& path);

}  // namespace rayset::scene

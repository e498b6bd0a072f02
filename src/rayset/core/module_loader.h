#pragma once

#include <string>

namespace rayset {

// Some dependencies are reached through modules (shared objects built with rayset) that are
// loaded on first use instead of linked: OpenCV's imgcodecs and videoio (core/io/opencv_media.h)
// and assimp (scene/mesh_import.h) bring hundreds of shared libraries, whose loading and
// relocation would cost every command, `rayset --help` included, a quarter of a second.
//
// Loads the module that the build wrote to `build_path` (or the file of that name beside the
// running binary, where one was put) and returns its entry point `symbol`. Throws Error naming
// the module and what it is needed for when it cannot be loaded.
void* LoadModuleSymbol(const std::string& build_path, const char* symbol,
                       const std::string& needed_for);

}  // namespace rayset

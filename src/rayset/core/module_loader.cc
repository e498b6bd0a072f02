#include "rayset/core/module_loader.h"

#include <dlfcn.h>

#include <filesystem>

#include "rayset/core/error.h"

namespace rayset {
namespace {

std::string ModulePath(const std::string& build_path) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path binary = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path beside = binary.parent_path() / fs::path(build_path).filename();
    if (fs::exists(beside, error)) return beside.string();
  }
  return build_path;
}

}  // namespace

void* LoadModuleSymbol(const std::string& build_path, const char* symbol,
                       const std::string& needed_for) {
  const std::string path = ModulePath(build_path);
  // Local: the module's libraries serve it alone and stay out of the global symbol scope.
  void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (module == nullptr)
    throw Error(fmt::format("cannot load {} (needed for {}): {}", path, needed_for, dlerror()));
  void* entry = dlsym(module, symbol);
  if (entry == nullptr) throw Error(fmt::format("{}: no {}: {}", path, symbol, dlerror()));
  return entry;
}

}  // namespace rayset

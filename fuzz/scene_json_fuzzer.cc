// ReadSceneJson (scene/scene_json.h) on arbitrary bytes: parsing, building the objects and
// committing the Embree scene.
#include "fuzz_input.h"
#include "rayset/scene/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rayset::fuzz::ReadFuzzInput(data, size, "scene.json", [](const std::string& path) {
    rayset::scene::ReadSceneJson(path);
  });
}

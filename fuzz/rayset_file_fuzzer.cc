// ReadRaysetFile (raysets/rayset_file.h): the .rayset container on arbitrary bytes.
#include "fuzz_input.h"
#include "rayset/raysets/rayset_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rayset::fuzz::ReadFuzzInput(data, size, "input.rayset", [](const std::string& path) {
    rayset::raysets::ReadRaysetFile(path);
  });
}

// ReadTransforms (core/io/transforms.h) on arbitrary bytes, without and with fallback intrinsics.
#include "fuzz_input.h"
#include "rayset/core/io/transforms.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rayset::fuzz::ReadFuzzInput(data, size, "transforms.json", [](const std::string& path) {
    try {
      rayset::ReadTransforms(path);
    } catch (const rayset::InputError&) {
    }
    const rayset::Intrinsics fallback = rayset::fuzz::SmallIntrinsics();
    rayset::ReadTransforms(path, &fallback);
  });
}

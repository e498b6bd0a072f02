// ReadFieldSteps (capture/field_steps.h): OUT/field/steps.json of `rayset video field`.
#include "fuzz_input.h"
#include "rayset/capture/field_steps.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rayset::fuzz::ReadFuzzInput(data, size, "steps.json", [](const std::string& path) {
    rayset::capture::ReadFieldSteps(path);
  });
}

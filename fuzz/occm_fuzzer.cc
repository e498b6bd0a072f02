// ReadOccm (raysets/occm.h): the .occm container on arbitrary bytes.
#include "fuzz_input.h"
#include "rayset/raysets/occm.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rayset::fuzz::ReadFuzzInput(
      data, size, "input.occm", [](const std::string& path) { rayset::raysets::ReadOccm(path); });
}

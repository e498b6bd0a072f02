// ReadOccm (raysets/occm_file.h): the .occm container on arbitrary bytes.
#include "fuzz_input.h"
#include "rayset/raysets/occm_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rayset::fuzz::ReadFuzzInput(
      data, size, "input.occm", [](const std::string& path) { rayset::raysets::ReadOccm(path); });
}

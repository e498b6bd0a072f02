// ReadPfm (core/io/pfm.h) on arbitrary bytes.
#include "fuzz_input.h"
#include "rayset/core/io/pfm.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rayset::fuzz::ReadFuzzInput(data, size, "input.pfm",
                                     [](const std::string& path) { rayset::ReadPfm(path); });
}

// ReadMorphRegions (morph/morph_regions.h): the R.json region file on arbitrary bytes.
#include "fuzz_input.h"
#include "rayset/morph/morph_regions.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rayset::fuzz::ReadFuzzInput(data, size, "regions.json", [](const std::string& path) {
    rayset::morph::ReadMorphRegions(path);
  });
}

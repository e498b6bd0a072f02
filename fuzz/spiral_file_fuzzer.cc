// ReadSpiralFile (spiral/spiral_file.h): the .spiral container on arbitrary bytes.
#include <vector>

#include "fuzz_input.h"
#include "rayset/core/io/binary_container.h"
#include "rayset/spiral/spiral_file.h"

namespace {

// A mutated file almost never matches its trailing checksum, which the reader checks once it has
// parsed the payload. So the checksum (core/io/binary_container.h) is made right, and a mutation
// that the tables accept reaches the end of the reader too.
void FixChecksum(std::vector<std::uint8_t>* file) {
  if (file->size() < rayset::kContainerPreambleBytes + 8) return;
  rayset::ContainerChecksum checksum;
  checksum.Add(file->data(), file->size() - 8);
  rayset::StoreLittleEndian<std::uint64_t>(checksum.value(), file->data() + file->size() - 8);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> file(data, data + size);
  FixChecksum(&file);
  return rayset::fuzz::ReadFuzzInput(
      file.data(), file.size(), "input.spiral",
      [](const std::string& path) { rayset::spiral::ReadSpiralFile(path); });
}

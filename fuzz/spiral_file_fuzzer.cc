// ReadSpiralFile (render/spiral/spiral_file.h): the .spiral container on arbitrary bytes.
#include <cstring>
#include <vector>

#include "fuzz_input.h"
#include "rayset/render/spiral/spiral_file.h"

namespace {

std::uint64_t LoadLe64(const std::uint8_t* bytes) {
  std::uint64_t value = 0;
  for (int i = 7; i >= 0; --i) value = value << 8 | bytes[i];
  return value;
}

// A mutated payload almost never matches the trailing checksum, which the reader checks before
// it parses the payload. So where the lengths of docs/formats.md are consistent the checksum
// (FNV-1a, 64-bit, of the payload) is made right, and the mutation reaches the payload's tables.
void FixChecksum(std::vector<std::uint8_t>* file) {
  const std::size_t size = file->size();
  if (size < 36) return;
  const std::uint64_t header_bytes = LoadLe64(file->data() + 12);
  if (header_bytes > size - 36) return;
  const std::size_t payload_at = 20 + header_bytes + 8;
  if (LoadLe64(file->data() + 20 + header_bytes) != size - payload_at - 8) return;
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (std::size_t i = payload_at; i < size - 8; ++i) hash = (hash ^ (*file)[i]) * 0x100000001b3ull;
  for (int i = 0; i < 8; ++i) (*file)[size - 8 + i] = std::uint8_t(hash >> (8 * i));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> file(data, data + size);
  FixChecksum(&file);
  return rayset::fuzz::ReadFuzzInput(
      file.data(), file.size(), "input.spiral",
      [](const std::string& path) { rayset::spiral::ReadSpiralFile(path); });
}

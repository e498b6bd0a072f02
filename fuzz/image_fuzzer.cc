// ReadImageRgb, ReadImageGray and ReadImageU16 (core/io/image_io.h) on PNG and JPEG bytes: the
// file check (core/io/image_integrity.h) and the libpng / libjpeg decoders of core/io. Inputs
// with another signature would go to OpenCV's own decoders, which OpenCV fuzzes (OSS-Fuzz), so
// they are left out here.
#include <cstring>

#include "fuzz_input.h"
#include "rayset/core/io/image_io.h"

namespace {

bool IsPngOrJpeg(const std::uint8_t* data, std::size_t size) {
  return (size >= 4 && std::memcmp(data, "\x89PNG", 4) == 0) ||
         (size >= 3 && std::memcmp(data, "\xFF\xD8\xFF", 3) == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!IsPngOrJpeg(data, size)) return -1;  // not added to the corpus
  return rayset::fuzz::ReadFuzzInput(data, size, "image", [](const std::string& path) {
    try {
      rayset::ReadImageRgb(path);
    } catch (const rayset::InputError&) {
    }
    try {
      rayset::ReadImageGray(path);
    } catch (const rayset::InputError&) {
    }
    rayset::ReadImageU16(path);
  });
}

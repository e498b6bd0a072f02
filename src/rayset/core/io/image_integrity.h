#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace rayset {

// Checks the bytes of a PNG or JPEG file before a codec sees them, so that a bad file is one
// InputError naming `path`, where the codecs print lines of their own (libpng's "Read Error",
// libjpeg's "Premature end of JPEG file"), libjpeg even decodes a truncated file without an
// error (grey where the data ended), and a small file may announce a huge image:
//   PNG: the signature, then chunks whose lengths stay inside the file and whose CRC-32s match,
//        up to IEND; IHDR's size within CheckImageSize's limits (core/limits.h).
//   JPEG: SOI, then marker segments whose lengths stay inside the file, through every scan to
//        EOI; the frame header's size within the same limits.
// Other formats (told by their first bytes) are left to the codec.
void CheckImageFile(std::span<const std::uint8_t> bytes, const std::string& path);

}  // namespace rayset

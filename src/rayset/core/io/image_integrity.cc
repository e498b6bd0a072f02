#include "rayset/core/io/image_integrity.h"

#include <algorithm>
#include <array>
#include <cstddef>

#include "rayset/core/error.h"
#include "rayset/core/limits.h"

namespace rayset {
namespace {

using Bytes = std::span<const std::uint8_t>;

std::uint32_t BigEndian32(Bytes bytes, std::size_t at) {
  return std::uint32_t(bytes[at]) << 24 | std::uint32_t(bytes[at + 1]) << 16 |
         std::uint32_t(bytes[at + 2]) << 8 | std::uint32_t(bytes[at + 3]);
}

std::uint32_t BigEndian16(Bytes bytes, std::size_t at) {
  return std::uint32_t(bytes[at]) << 8 | std::uint32_t(bytes[at + 1]);
}

// CRC-32 of ISO 3309 / ITU-T V.42 (reflected polynomial 0xEDB88320), as PNG's chunks carry it.
std::uint32_t Crc32(Bytes bytes) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const std::uint8_t byte : bytes) crc = table[(crc ^ byte) & 0xFF] ^ (crc >> 8);
  return crc ^ 0xFFFFFFFFu;
}

constexpr std::array<std::uint8_t, 8> kPngSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

void CheckPng(Bytes bytes, const std::string& path) {
  std::size_t at = kPngSignature.size();
  bool header_seen = false;
  while (true) {
    CheckInput(at + 12 <= bytes.size(), "{}: truncated PNG (ends after {} bytes, before IEND)",
               path, bytes.size());
    const std::uint32_t length = BigEndian32(bytes, at);
    const std::string type(reinterpret_cast<const char*>(&bytes[at + 4]), 4);
    CheckInput(length <= bytes.size() - at - 12,
               "{}: truncated PNG (chunk '{}' of {} bytes runs past the end of the file)", path,
               type, length);
    const Bytes type_and_data = bytes.subspan(at + 4, 4 + length);
    CheckInput(Crc32(type_and_data) == BigEndian32(bytes, at + 8 + length),
               "{}: corrupt PNG (chunk '{}' fails its CRC)", path, type);
    if (type == "IHDR") {
      CheckInput(length >= 8, "{}: corrupt PNG (IHDR of {} bytes)", path, length);
      CheckImageSize(BigEndian32(bytes, at + 8), BigEndian32(bytes, at + 12), path);
      header_seen = true;
    }
    if (type == "IEND") break;
    at += 12 + std::size_t(length);
  }
  CheckInput(header_seen, "{}: corrupt PNG (no IHDR)", path);
}

void CheckJpeg(Bytes bytes, const std::string& path) {
  const auto truncated = [&] {
    throw InputError(
        fmt::format("{}: truncated JPEG (ends after {} bytes, before EOI)", path, bytes.size()));
  };
  std::size_t at = 2;  // after SOI
  bool frame_seen = false;
  while (true) {
    if (at + 2 > bytes.size()) truncated();
    CheckInput(bytes[at] == 0xFF, "{}: corrupt JPEG (no marker at byte {})", path, at);
    while (at + 1 < bytes.size() && bytes[at + 1] == 0xFF) ++at;  // fill bytes
    if (at + 2 > bytes.size()) truncated();
    const std::uint8_t marker = bytes[at + 1];
    at += 2;
    if (marker == 0xD9) break;                                           // EOI
    if ((marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) continue;  // no length
    if (at + 2 > bytes.size()) truncated();
    const std::uint32_t length = BigEndian16(bytes, at);
    CheckInput(length >= 2, "{}: corrupt JPEG (segment of length {} at byte {})", path, length, at);
    if (at + length > bytes.size()) truncated();
    // SOF0..SOF15 but DHT (C4), JPG (C8) and DAC (CC): the frame header with the image size.
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
      CheckInput(length >= 7, "{}: corrupt JPEG (frame header of {} bytes)", path, length);
      CheckImageSize(BigEndian16(bytes, at + 5), BigEndian16(bytes, at + 3), path);
      frame_seen = true;
    }
    at += length;
    if (marker != 0xDA) continue;
    // The entropy-coded data of a scan ends at the first marker that is neither a stuffed 0xFF
    // (FF 00) nor a restart marker (FF D0..D7).
    while (true) {
      const auto next = std::find(bytes.begin() + std::ptrdiff_t(at), bytes.end(), 0xFF);
      at = std::size_t(next - bytes.begin());
      if (at + 1 >= bytes.size()) truncated();
      const std::uint8_t after = bytes[at + 1];
      if (after == 0x00 || (after >= 0xD0 && after <= 0xD7)) {
        at += 2;
        continue;
      }
      break;
    }
  }
  CheckInput(frame_seen, "{}: corrupt JPEG (no frame header)", path);
}

}  // namespace

void CheckImageFile(Bytes bytes, const std::string& path) {
  if (bytes.size() >= kPngSignature.size() &&
      std::equal(kPngSignature.begin(), kPngSignature.end(), bytes.begin()))
    CheckPng(bytes, path);
  else if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF)
    CheckJpeg(bytes, path);
}

}  // namespace rayset

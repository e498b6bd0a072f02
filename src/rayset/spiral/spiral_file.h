#pragma once

#include <string>

#include "rayset/spiral/spiral_object.h"

namespace rayset::spiral {

// The .spiral file (docs/formats.md, "Spiral texture file"): the magic bytes "RSSPIRAL", a
// little-endian u32 version (kSpiralFileVersion), a u64 length and a JSON header (each texture's
// rayset parameters, layered-depth-image size and depth range, view-dependent encoding), a u64
// length and the binary payload (per texture: layer counts, depth codes, colours, codebook, image
// codes), then the payload's 64-bit FNV-1a checksum.
inline constexpr std::uint32_t kSpiralFileVersion = 1;

// Throws InputError when the file cannot be written.
void WriteSpiralFile(const std::string& path, const SpiralObject& object);
// Reads and checks a file (magic, version, lengths, checksum, and that every table fits the
// header) and decodes the view-dependent images. Throws InputError naming the file and the
// problem for a missing, foreign, truncated, newer or corrupt file.
SpiralObject ReadSpiralFile(const std::string& path);

}  // namespace rayset::spiral

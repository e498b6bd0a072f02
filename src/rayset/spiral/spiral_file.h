#pragma once

#include <cstdint>
#include <string>

#include "rayset/spiral/spiral_object.h"

namespace rayset::spiral {

// The .spiral file (docs/formats.md, "Spiral texture file"): a binary container
// (core/io/binary_container.h) with the magic bytes "RSSPIRAL", of version kSpiralFileVersion,
// whose JSON header holds each texture's rayset parameters, layered-depth-image size and depth
// range and view-dependent encoding, and whose payload holds per texture its layer counts, depth
// codes, colours, codebook and image codes.
inline constexpr std::uint32_t kSpiralFileVersion = 3;

// Throws InputError when the file cannot be written.
void WriteSpiralFile(const std::string& path, const SpiralObject& object);
// Reads and checks a file (magic, version, lengths, checksum, and that every table fits the
// header) and decodes the view-dependent images. Throws InputError naming the file and the
// problem for a missing, foreign, truncated, newer or corrupt file.
SpiralObject ReadSpiralFile(const std::string& path);

}  // namespace rayset::spiral

#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rayset/core/attributes.h"
#include "rayset/core/rayset.h"

namespace rayset::raysets {

// The rayset container (docs/formats.md, "Rayset container"): a built rayset, its support
// function and lattice (as ToJson), and its sampled attribute function A as an AttributeStore, in
// a binary container (core/io/binary_container.h) of version kRaysetFileVersion:
//
//   header    {"rayset": {…ToJson…}, "samples": N,
//              "channels": [{"name": "color", "components": 3}, …],
//              "sample_type": "float32", "byte_order": "little"}, padded with spaces so that the
//             data starts at a multiple of 8
//   payload   each channel in header order: N · components float32 little-endian, sample by
//             sample (the sample index of the lattice, first axis fastest)
inline constexpr std::uint32_t kRaysetFileVersion = 2;

struct RaysetFileChannel {
  std::string name;
  int components = 1;
};

// Everything but the attribute data, checked: the header parses, the rayset rebuilds, the sample
// count matches its lattice, and the file's size is exactly what the header announces.
struct RaysetFileInfo {
  std::uint32_t version = 0;
  std::unique_ptr<Rayset> rayset;
  std::int64_t num_samples = 0;
  std::vector<RaysetFileChannel> channels;
  // Where the channel data starts in the file.
  std::uint64_t data_offset = 0;
};

struct RaysetFile {
  std::unique_ptr<Rayset> rayset;
  AttributeStore attributes;
};

// True when the file exists and starts with the container's magic bytes.
bool HasRaysetFileMagic(const std::string& path);

// Throw InputError naming the file for a missing, foreign (no magic), wrong-version, truncated,
// overlong or inconsistent file.
RaysetFileInfo ReadRaysetFileInfo(const std::string& path);
RaysetFile ReadRaysetFile(const std::string& path);

// Throws InputError when `attributes` does not hold one sample per lattice sample of `rayset`
// or the file cannot be written.
void WriteRaysetFile(const std::string& path, const Rayset& rayset,
                     const AttributeStore& attributes);

}  // namespace rayset::raysets

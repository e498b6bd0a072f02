#include "rayset/raysets/occm_file.h"

#include <cstdint>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/binary_container.h"

namespace rayset::raysets {
namespace {

constexpr ContainerKind kOccmKind = {{'R', 'A', 'Y', 'S', 'O', 'C', 'C', 'M'}, "an .occm file"};

// The header's keys as written (the rayset, the depth width), checked.
struct OccmHeader {
  OccmRayset rayset;
  int depth_bits = 0;
};

OccmHeader ParseHeader(const std::string& path, const std::string& text) {
  try {
    const nlohmann::json header = nlohmann::json::parse(text);
    CheckInput(header.at("format").get<std::string>() == "rayset-occm",
               "header format is not rayset-occm");
    OccmHeader parsed{OccmRayset::FromJson(header.at("rayset")),
                      header.at("depth_bits").get<int>()};
    CheckInput(parsed.depth_bits == 8 || parsed.depth_bits == 16, "depth_bits {}",
               parsed.depth_bits);
    CheckInput(parsed.rayset.lattice().axis(1).count == parsed.rayset.size().angles,
               "it describes an angle slab");
    return parsed;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("'{}' has a corrupt header: {}", path, e.what()));
  } catch (const InputError& e) {
    throw InputError(fmt::format("'{}' has a corrupt header: {}", path, e.what()));
  }
}

}  // namespace

void WriteOccm(const std::string& path, const Occm& occm) {
  const OccmSize& size = occm.size();
  const std::uint64_t samples = std::uint64_t(size.samples());
  const nlohmann::json header = {
      {"format", "rayset-occm"},
      {"version", kOccmFileVersion},
      {"rayset", occm.rayset().ToJson()},
      {"color", "srgb8"},
      {"depth_bits", occm.depth_bits()},
      {"layout", "column (i, j) at (j * mosaics + i) * rows, rows top to bottom"},
      {"color_bytes", samples * 3},
      {"depth_bytes", samples * (occm.depth_bits() / 8)},
      {"coverage", "u8, 255 = the whole cell"},
      {"coverage_bytes", samples}};
  ContainerWriter out(path, kOccmKind, kOccmFileVersion, header.dump());
  out.Write(occm.color_bytes().data(), occm.color_bytes().size());
  if (occm.depth_bits() == 8) {
    out.Write(occm.depth8_bytes().data(), occm.depth8_bytes().size());
  } else {
    // Depth codes little-endian, whatever the host.
    std::vector<unsigned char> bytes(samples * 2);
    for (std::uint64_t n = 0; n < samples; ++n)
      StoreLittleEndian<std::uint16_t>(occm.depth16_values()[n], &bytes[2 * n]);
    out.Write(bytes.data(), bytes.size());
  }
  out.Write(occm.coverage_bytes().data(), occm.coverage_bytes().size());
  out.Close();
}

bool HasOccmMagic(const std::string& path) { return HasContainerMagic(path, kOccmKind); }

Occm ReadOccm(const std::string& path) {
  ContainerReader in(path, kOccmKind, kOccmFileVersion);
  OccmHeader header = ParseHeader(path, in.header());
  const std::uint64_t samples = std::uint64_t(header.rayset.size().samples());
  in.ExpectPayloadBytes(samples * (3 + header.depth_bits / 8 + 1));

  Occm occm(std::move(header.rayset), header.depth_bits);
  in.Read(occm.color_bytes().data(), samples * 3);
  if (occm.depth_bits() == 8) {
    in.Read(occm.depth8_bytes().data(), samples);
  } else {
    std::vector<unsigned char> bytes(samples * 2);
    in.Read(bytes.data(), bytes.size());
    for (std::uint64_t n = 0; n < samples; ++n)
      occm.depth16_values()[n] = LoadLittleEndian<std::uint16_t>(&bytes[2 * n]);
  }
  std::vector<std::uint8_t>& coverage = occm.coverage_bytes();
  in.Read(coverage.data(), samples);
  in.Close();
  // A coverage is 0 exactly on the misses.
  for (std::uint64_t n = 0; n < samples; ++n) {
    const bool hit =
        occm.depth_bits() == 8 ? occm.depth8_bytes()[n] != 0 : occm.depth16_values()[n] != 0;
    CheckInput(hit == (coverage[n] != 0), "'{}' is corrupt: sample {} has coverage {} on a {}",
               path, n, coverage[n], hit ? "hit" : "miss");
  }
  return occm;
}

}  // namespace rayset::raysets

#include "rayset/raysets/occm_file.h"

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/binary_container.h"
#include "rayset/raysets/testing.h"

namespace rayset::raysets {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("rayset_occm_file_" + name)).string();
}

// A tilted cylinder's OCCM with random colours, depth codes and coverages.
Occm SmallOccm(int depth_bits) {
  const OccmRayset rayset(testing::TiltedOccmCylinder(), {5, 12, 7});
  Occm occm(rayset, depth_bits);
  std::mt19937 rng(1);
  for (std::uint8_t& byte : occm.color_bytes()) byte = std::uint8_t(rng());
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 5; ++i)
      for (int k = 0; k < 7; ++k)
        occm.set_depth_code(i, j, k, std::uint16_t(rng() % (depth_bits == 8 ? 256 : 65536)));
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 5; ++i)
      for (int k = 0; k < 7; ++k)
        if (occm.depth_code(i, j, k) != 0)
          occm.set_coverage(i, j, k, std::uint8_t(1 + rng() % 255));
  return occm;
}

TEST(OccmFileTest, RoundTripsBothDepthWidths) {
  for (int bits : {8, 16}) {
    const Occm occm = SmallOccm(bits);
    const std::string path = TempPath("roundtrip.occm");
    WriteOccm(path, occm);
    EXPECT_TRUE(HasOccmMagic(path));
    const Occm back = ReadOccm(path);
    EXPECT_EQ(back.depth_bits(), bits);
    EXPECT_EQ(back.rayset().ToJson(), occm.rayset().ToJson());
    EXPECT_EQ(back.color_bytes(), occm.color_bytes());
    EXPECT_EQ(back.depth8_bytes(), occm.depth8_bytes());
    EXPECT_EQ(back.depth16_values(), occm.depth16_values());
    EXPECT_EQ(back.coverage_bytes(), occm.coverage_bytes());
  }
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteAll(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// Expects ReadOccm to throw InputError whose message names the file and contains `words`.
void ExpectLoadError(const std::string& path, const std::string& words) {
  try {
    ReadOccm(path);
    ADD_FAILURE() << "no error for " << path;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(words), std::string::npos) << message;
  }
}

// `bytes` (a file without its checksum) with the container's checksum appended (the checksum
// itself is checked against its definition in core/io/binary_container_test.cc).
std::string WithChecksum(std::string bytes) {
  ContainerChecksum checksum;
  checksum.Add(bytes.data(), bytes.size());
  unsigned char trailer[8];
  StoreLittleEndian<std::uint64_t>(checksum.value(), trailer);
  bytes.append(reinterpret_cast<const char*>(trailer), 8);
  return bytes;
}

TEST(OccmFileTest, RefusesOtherVersionsAndCoveragesThatContradictTheDepths) {
  const Occm occm = SmallOccm(8);
  const std::string path = TempPath("versions.occm");
  WriteOccm(path, occm);
  const std::string bytes = ReadAll(path);
  // Versions 1 and 2 (before the shared container's checksum) are refused with a reason.
  for (char version : {1, 2}) {
    std::string old = bytes.substr(0, bytes.size() - 8);
    old[8] = version;
    WriteAll(path, WithChecksum(old));
    ExpectLoadError(path, fmt::format("version {}; this build reads version 3", int(version)));
  }
  // A coverage on a miss.
  const std::size_t samples = std::size_t(occm.size().samples());
  std::string inconsistent = bytes.substr(0, bytes.size() - 8);
  std::size_t miss = 0;
  while (occm.depth8_bytes()[miss] != 0) ++miss;
  inconsistent[inconsistent.size() - samples + miss] = 7;
  WriteAll(path, WithChecksum(inconsistent));
  ExpectLoadError(path, "coverage 7 on a miss");
}

TEST(OccmFileTest, RejectsMissingForeignTruncatedAndCorruptFiles) {
  const std::string good = TempPath("good.occm");
  WriteOccm(good, SmallOccm(8));
  const std::string bytes = ReadAll(good);

  ExpectLoadError(TempPath("missing.occm"), "no such file");
  const std::string foreign = TempPath("foreign.occm");
  WriteAll(foreign, "P6\n4 4\n255\n" + std::string(48, 'x'));
  ExpectLoadError(foreign, "not an .occm file");
  WriteAll(foreign, "");
  ExpectLoadError(foreign, "not an .occm file");
  EXPECT_FALSE(HasOccmMagic(foreign));

  const std::string truncated = TempPath("truncated.occm");
  for (std::size_t keep = 8; keep < bytes.size(); keep += keep < 64 ? 1 : 37) {
    WriteAll(truncated, bytes.substr(0, keep));
    ExpectLoadError(truncated, "truncated");
  }
  const std::string corrupt = TempPath("corrupt.occm");
  std::string flipped = bytes;
  flipped[bytes.size() - 100] ^= 0x10;
  WriteAll(corrupt, flipped);
  ExpectLoadError(corrupt, "checksum");
  std::string version = bytes;
  version[8] = 9;
  WriteAll(corrupt, version);
  ExpectLoadError(corrupt, "version 9");
  std::string header = bytes;
  header[24] = '#';
  WriteAll(corrupt, header);
  ExpectLoadError(corrupt, "corrupt header");
  WriteAll(corrupt, bytes + "extra");
  ExpectLoadError(corrupt, "trailing");
}

}  // namespace
}  // namespace rayset::raysets

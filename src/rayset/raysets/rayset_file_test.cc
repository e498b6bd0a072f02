#include "rayset/raysets/rayset_file.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/binary_container.h"
#include "rayset/raysets/light_slab.h"

namespace rayset::raysets {
namespace {

std::string TempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "rayset_raysets_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

LightSlab TestSlab() {
  return LightSlab({Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()},
                   {Vec3(0, 0, 1), Vec3::UnitX(), Vec3::UnitY()},
                   Lattice({{"u", 2, 0, 1}, {"v", 3, 0, 1}, {"s", 4, 0, 1}, {"t", 5, 0, 1}}));
}

AttributeStore TestAttributes(std::int64_t samples) {
  AttributeStore store(samples);
  AttributeChannel& color = store.Add("color", 3);
  for (std::size_t i = 0; i < color.values.size(); ++i) color.values[i] = 0.001f * float(i);
  AttributeChannel& depth = store.Add("depth", 1);
  for (std::size_t i = 0; i < depth.values.size(); ++i)
    depth.values[i] = i % 7 == 0 ? std::numeric_limits<float>::infinity() : float(i) + 0.5f;
  return store;
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// A container written by hand from docs/formats.md, independently of WriteRaysetFile: `data_floats`
// floats 0, 1, 2, … after the header (unpadded: the padding is the writer's choice).
std::string HandMadeContainer(const nlohmann::json& header, std::uint32_t version,
                              std::size_t data_floats) {
  std::string text = header.dump();
  std::string bytes = "\x89RAYSET\n";
  for (int i = 0; i < 4; ++i) bytes.push_back(char((version >> (8 * i)) & 0xff));
  bytes.append(4, '\0');
  for (int i = 0; i < 8; ++i) bytes.push_back(char((std::uint64_t(text.size()) >> (8 * i)) & 0xff));
  bytes += text;
  for (std::size_t i = 0; i < data_floats; ++i) {
    const float value = float(i);
    char raw[4];
    std::memcpy(raw, &value, 4);
    bytes.append(raw, 4);  // the test hosts are little-endian
  }
  ContainerChecksum checksum;  // checked against its definition in binary_container_test.cc
  checksum.Add(bytes.data(), bytes.size());
  for (int i = 0; i < 8; ++i) bytes.push_back(char((checksum.value() >> (8 * i)) & 0xff));
  return bytes;
}

nlohmann::json ValidHeader() {
  return {{"rayset", TestSlab().ToJson()},
          {"samples", 120},
          {"channels", {{{"name", "depth"}, {"components", 1}}}},
          {"sample_type", "float32"},
          {"byte_order", "little"}};
}

// Expects ReadRaysetFile to throw an InputError that names the file and contains `fragment`.
void ExpectRejected(const std::string& path, const std::string& fragment) {
  try {
    ReadRaysetFile(path);
    ADD_FAILURE() << "accepted " << path;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
  }
}

TEST(RaysetFileTest, RoundTripKeepsRaysetAndEveryValue) {
  const std::string path = TempPath("round_trip.rayset");
  const LightSlab slab = TestSlab();
  const AttributeStore attributes = TestAttributes(slab.lattice().size());
  WriteRaysetFile(path, slab, attributes);
  const RaysetFile file = ReadRaysetFile(path);
  EXPECT_EQ(file.rayset->ToJson(), slab.ToJson());
  ASSERT_EQ(file.attributes.channels().size(), 2u);
  for (const AttributeChannel& original : attributes.channels()) {
    const AttributeChannel& read = file.attributes.Get(original.name);
    EXPECT_EQ(read.components, original.components);
    ASSERT_EQ(read.values.size(), original.values.size());
    EXPECT_EQ(
        std::memcmp(read.values.data(), original.values.data(), read.values.size() * sizeof(float)),
        0);
  }
  const RaysetFileInfo info = ReadRaysetFileInfo(path);
  EXPECT_EQ(info.version, kRaysetFileVersion);
  EXPECT_EQ(info.num_samples, 120);
  EXPECT_EQ(info.data_offset % 8, 0u);
  EXPECT_EQ(std::filesystem::file_size(path), info.data_offset + 120 * 4 * sizeof(float) + 8);
  EXPECT_TRUE(HasRaysetFileMagic(path));
}

TEST(RaysetFileTest, ReadsAHandMadeFileLaidOutAsDocumented) {
  const std::string path = TempPath("hand_made.rayset");
  WriteBytes(path, HandMadeContainer(ValidHeader(), 2, 120));
  const RaysetFile file = ReadRaysetFile(path);
  EXPECT_EQ(file.rayset->type(), "light_slab");
  EXPECT_EQ(file.attributes.Get("depth").values[17], 17.f);
}

TEST(RaysetFileTest, MissingAndForeignFilesAreRejected) {
  ExpectRejected(TempPath("does_not_exist.rayset"), "no such file");
  const std::string foreign = TempPath("foreign.rayset");
  WriteBytes(foreign, std::string("\x89PNG\r\n\x1a\n") + std::string(64, '\0'));
  ExpectRejected(foreign, "not a rayset container");
  WriteBytes(foreign, "");
  ExpectRejected(foreign, "not a rayset container");
  EXPECT_FALSE(HasRaysetFileMagic(foreign));
  WriteBytes(foreign, "\x89RAYSET\n");
  ExpectRejected(foreign, "truncated");
}

TEST(RaysetFileTest, OtherVersionsAreRejected) {
  // Version 1 (no checksum) and any later version: the message names both versions.
  const std::string path = TempPath("version.rayset");
  WriteBytes(path, HandMadeContainer(ValidHeader(), 1, 120));
  ExpectRejected(path, "version 1; this build reads version 2");
  WriteBytes(path, HandMadeContainer(ValidHeader(), 3, 120));
  ExpectRejected(path, "version 3");
}

TEST(RaysetFileTest, AChangedByteIsRejectedByTheChecksum) {
  const std::string path = TempPath("flipped.rayset");
  std::string bytes = HandMadeContainer(ValidHeader(), 2, 120);
  bytes[bytes.size() - 20] ^= 0x01;  // a bit of the last float
  WriteBytes(path, bytes);
  ExpectRejected(path, "checksum");
}

TEST(RaysetFileTest, EveryTruncationIsRejected) {
  const std::string path = TempPath("whole.rayset");
  WriteRaysetFile(path, TestSlab(), TestAttributes(120));
  const std::string bytes = ReadBytes(path);
  const std::string cut = TempPath("cut.rayset");
  for (std::size_t size = 0; size < bytes.size(); size += (size < 64 ? 1 : 97)) {
    WriteBytes(cut, bytes.substr(0, size));
    EXPECT_THROW(ReadRaysetFile(cut), InputError) << "cut at " << size;
  }
  WriteBytes(cut, bytes.substr(0, bytes.size() - 1));
  ExpectRejected(cut, "truncated");
  WriteBytes(cut, bytes + "extra");
  ExpectRejected(cut, "trailing bytes");
}

TEST(RaysetFileTest, InconsistentHeadersAreRejected) {
  const std::string path = TempPath("inconsistent.rayset");
  nlohmann::json header = ValidHeader();
  header["samples"] = 100;
  WriteBytes(path, HandMadeContainer(header, 2, 100));
  ExpectRejected(path, "lattice has 120");

  header = ValidHeader();
  header["channels"].push_back({{"name", "depth"}, {"components", 1}});
  WriteBytes(path, HandMadeContainer(header, 2, 240));
  ExpectRejected(path, "appears twice");

  header = ValidHeader();
  header["channels"][0]["components"] = -3;
  WriteBytes(path, HandMadeContainer(header, 2, 120));
  ExpectRejected(path, "components");

  header = ValidHeader();
  header["rayset"]["type"] = "hologram";
  WriteBytes(path, HandMadeContainer(header, 2, 120));
  ExpectRejected(path, "unknown rayset type");

  header = ValidHeader();
  header["byte_order"] = 7;
  WriteBytes(path, HandMadeContainer(header, 2, 120));
  ExpectRejected(path, "rayset container");

  std::string bytes = HandMadeContainer(ValidHeader(), 2, 120);
  bytes[24] = 'x';  // the JSON text's opening brace
  WriteBytes(path, bytes);
  ExpectRejected(path, "malformed");

  // A header length far past the end of the file.
  bytes = HandMadeContainer(ValidHeader(), 2, 120);
  bytes[23] = '\x7f';
  WriteBytes(path, bytes);
  ExpectRejected(path, "truncated");
}

TEST(RaysetFileTest, WriterChecksTheSampleCount) {
  EXPECT_THROW(WriteRaysetFile(TempPath("bad.rayset"), TestSlab(), TestAttributes(7)), InputError);
}

}  // namespace
}  // namespace rayset::raysets

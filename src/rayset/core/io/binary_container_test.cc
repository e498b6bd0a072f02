#include "rayset/core/io/binary_container.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/core/input_error_message.h"

namespace rayset {
namespace {

constexpr ContainerKind kTestKind = {{'R', 'S', 'T', 'E', 'S', 'T', '0', '1'}, "a test container"};

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("rayset_container_" + name)).string();
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteAll(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// The checksum as docs/formats.md defines it, written out independently of ContainerChecksum.
std::uint64_t ChecksumByDefinition(const std::string& bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  std::size_t n = 0;
  for (; n + 8 <= bytes.size(); n += 8) {
    std::uint64_t word = 0;
    for (int b = 7; b >= 0; --b) word = (word << 8) | std::uint8_t(bytes[n + b]);
    hash = (hash ^ word) * 0x100000001b3ull;
  }
  for (; n < bytes.size(); ++n) hash = (hash ^ std::uint8_t(bytes[n])) * 0x100000001b3ull;
  return hash;
}

// A container laid out by hand as docs/formats.md describes it.
std::string HandMade(std::uint32_t version, const std::string& header, const std::string& payload) {
  std::string bytes(kTestKind.magic.data(), 8);
  for (int b = 0; b < 4; ++b) bytes.push_back(char((version >> (8 * b)) & 0xff));
  bytes.append(4, '\0');
  for (int b = 0; b < 8; ++b)
    bytes.push_back(char((std::uint64_t(header.size()) >> (8 * b)) & 0xff));
  bytes += header + payload;
  const std::uint64_t checksum = ChecksumByDefinition(bytes);
  for (int b = 0; b < 8; ++b) bytes.push_back(char((checksum >> (8 * b)) & 0xff));
  return bytes;
}

std::string Payload() {
  std::string payload;
  for (int n = 0; n < 1000; ++n) payload.push_back(char((n * 37 + 11) & 0xff));
  return payload;
}

// Reads a whole container of version 4 in pieces of `piece` bytes.
std::string ReadPayload(const std::string& path, std::size_t piece, std::string* header = nullptr) {
  ContainerReader in(path, kTestKind, 4);
  if (header != nullptr) *header = in.header();
  std::string payload(in.payload_bytes(), '\0');
  for (std::size_t at = 0; at < payload.size(); at += piece)
    in.Read(payload.data() + at, std::min(piece, payload.size() - at));
  in.Close();
  return payload;
}

TEST(BinaryContainerTest, LittleEndianIntegers) {
  unsigned char bytes[8];
  StoreLittleEndian<std::uint32_t>(0x01020304u, bytes);
  EXPECT_EQ(bytes[0], 0x04);
  EXPECT_EQ(bytes[3], 0x01);
  EXPECT_EQ(LoadLittleEndian<std::uint32_t>(bytes), 0x01020304u);
  StoreLittleEndian<std::uint64_t>(0xfedcba9876543210ull, bytes);
  EXPECT_EQ(bytes[0], 0x10);
  EXPECT_EQ(bytes[7], 0xfe);
  EXPECT_EQ(LoadLittleEndian<std::uint64_t>(bytes), 0xfedcba9876543210ull);
  StoreLittleEndian<std::uint16_t>(0xbeef, bytes);
  EXPECT_EQ(LoadLittleEndian<std::uint16_t>(bytes), 0xbeef);
}

TEST(BinaryContainerTest, WritesTheDocumentedLayoutWhateverThePieces) {
  const std::string path = TempPath("written.bin");
  const std::string payload = Payload();
  ContainerWriter out(path, kTestKind, 4, "{\"k\": 1}");
  for (std::size_t at = 0, piece = 1; at < payload.size(); at += piece, piece = piece % 13 + 2)
    out.Write(payload.data() + at, std::min(piece, payload.size() - at));
  out.Close();
  EXPECT_EQ(ReadAll(path), HandMade(4, "{\"k\": 1}", payload));
  EXPECT_TRUE(HasContainerMagic(path, kTestKind));
}

TEST(BinaryContainerTest, ReadsAHandMadeFileInAnyPieces) {
  const std::string path = TempPath("hand_made.bin");
  WriteAll(path, HandMade(4, "{\"header\": true}", Payload()));
  for (std::size_t piece : {1, 7, 8, 9, 1000}) {
    std::string header;
    EXPECT_EQ(ReadPayload(path, piece, &header), Payload()) << piece;
    EXPECT_EQ(header, "{\"header\": true}");
  }
}

TEST(BinaryContainerTest, ForeignMissingAndOtherVersionsAreRefused) {
  const std::string path = TempPath("bad.bin");
  EXPECT_EQ(InputErrorMessage([&] { ContainerReader(TempPath("missing.bin"), kTestKind, 4); }),
            "cannot read '" + TempPath("missing.bin") + "': no such file");
  WriteAll(path, "\x89PNG\r\n\x1a\n" + std::string(64, '\0'));
  EXPECT_EQ(InputErrorMessage([&] { ContainerReader(path, kTestKind, 4); }),
            "'" + path + "' is not a test container (wrong magic bytes)");
  EXPECT_FALSE(HasContainerMagic(path, kTestKind));
  WriteAll(path, "");
  EXPECT_EQ(InputErrorMessage([&] { ContainerReader(path, kTestKind, 4); }),
            "'" + path + "' is not a test container (wrong magic bytes)");
  WriteAll(path, HandMade(3, "{}", Payload()));
  EXPECT_EQ(InputErrorMessage([&] { ContainerReader(path, kTestKind, 4); }),
            "'" + path + "' is a test container of version 3; this build reads version 4");
}

TEST(BinaryContainerTest, EveryTruncationIsRefused) {
  const std::string whole = HandMade(4, "{\"k\": [1, 2, 3]}", Payload());
  const std::string path = TempPath("cut.bin");
  for (std::size_t size = 8; size < whole.size(); size += size < 80 ? 1 : 61) {
    WriteAll(path, whole.substr(0, size));
    const std::string message = InputErrorMessage([&] {
      ContainerReader in(path, kTestKind, 4);
      in.ExpectPayloadBytes(Payload().size());
    });
    EXPECT_NE(message.find("truncated"), std::string::npos) << size << ": " << message;
  }
}

TEST(BinaryContainerTest, CorruptionIsRefused) {
  const std::string whole = HandMade(4, "{}", Payload());
  const std::string path = TempPath("corrupt.bin");
  // A changed payload byte: the checksum.
  std::string flipped = whole;
  flipped[40] ^= 0x20;
  WriteAll(path, flipped);
  EXPECT_NE(InputErrorMessage([&] { ReadPayload(path, 64); }).find("checksum does not match"),
            std::string::npos);
  // A header length past the end of the file.
  std::string header = whole;
  header[23] = '\x7f';
  WriteAll(path, header);
  EXPECT_NE(InputErrorMessage([&] { ContainerReader(path, kTestKind, 4); }).find("truncated"),
            std::string::npos);
  // Bytes after what the header implies, a read past the payload, a payload left unread.
  WriteAll(path, whole);
  EXPECT_NE(InputErrorMessage([&] {
              ContainerReader(path, kTestKind, 4).ExpectPayloadBytes(999);
            }).find("trailing bytes"),
            std::string::npos);
  EXPECT_NE(InputErrorMessage([&] {
              ContainerReader in(path, kTestKind, 4);
              std::string buffer(1001, '\0');
              in.Read(buffer.data(), buffer.size());
            }).find("payload ends early"),
            std::string::npos);
  EXPECT_NE(InputErrorMessage([&] {
              ContainerReader in(path, kTestKind, 4);
              char byte;
              in.Read(&byte, 1);
              EXPECT_EQ(in.remaining_bytes(), 999u);
              in.Close();
            }).find("999 payload bytes left over"),
            std::string::npos);
}

}  // namespace
}  // namespace rayset

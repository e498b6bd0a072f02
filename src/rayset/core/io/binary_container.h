#pragma once

#include <array>
#include <cstdint>
#include <fstream>
#include <string>

#include "rayset/core/io/atomic_file.h"

namespace rayset {

// The binary container that `.rayset`, `.occm` and `.spiral` files share (docs/formats.md,
// "Binary containers"), all integers little-endian:
//
//   bytes 0–7    the format's magic bytes
//   bytes 8–11   u32 format version
//   bytes 12–15  u32 reserved, 0
//   bytes 16–23  u64 header length H
//   H bytes      JSON header, UTF-8
//   payload      the format's binary data, to 8 bytes before the end
//   last 8       u64 checksum: 64-bit FNV-1a of every byte before it, taken as consecutive
//                8-byte little-endian words and then the last (fewer than 8) bytes one by one
//
// The reader checks the preamble against the file's size before it allocates anything, and the
// checksum once the payload has been read; every failure is an InputError naming the file.

struct ContainerKind {
  std::array<char, 8> magic;
  // How messages name a file of this kind, with its article: "a rayset container", "an .occm
  // file", ….
  const char* name;
};

inline constexpr std::uint64_t kContainerPreambleBytes = 8 + 4 + 4 + 8;
// A bound on the JSON header, far beyond any real one, so that a corrupt length is an error.
inline constexpr std::uint64_t kMaxContainerHeaderBytes = std::uint64_t(1) << 26;

// Little-endian integers, whatever the host.
template <typename T>
void StoreLittleEndian(T value, unsigned char* bytes) {
  for (std::size_t i = 0; i < sizeof(T); ++i)
    bytes[i] = static_cast<unsigned char>(value >> (8 * i));
}
template <typename T>
T LoadLittleEndian(const unsigned char* bytes) {
  T value = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) value |= T(T(bytes[i]) << (8 * i));
  return value;
}

// The container's checksum over a byte stream fed in pieces of any size.
class ContainerChecksum {
 public:
  void Add(const void* data, std::size_t bytes);
  // The checksum of everything added so far.
  std::uint64_t value() const;

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ull;
  // The bytes of an unfinished word.
  unsigned char pending_[8] = {};
  int pending_bytes_ = 0;
};

// True when the file exists and starts with the kind's magic bytes.
bool HasContainerMagic(const std::string& path, const ContainerKind& kind);

// Writes a container: the preamble and header on construction, the payload in pieces, the
// checksum on Close(). The file is written through an AtomicFile, so it appears whole at Close()
// or not at all. Throws InputError when the file cannot be written.
class ContainerWriter {
 public:
  ContainerWriter(const std::string& path, const ContainerKind& kind, std::uint32_t version,
                  const std::string& header);
  void Write(const void* data, std::size_t bytes);
  void Close();

 private:
  AtomicFile file_;
  std::ofstream& out_;
  ContainerChecksum checksum_;
};

// Reads a container of one version: the constructor checks the preamble (the file exists, is at
// least a preamble and a checksum long, carries the magic and the version, and its header fits)
// and reads the header; Read() takes the payload in pieces; Close() checks that all of it was
// read and that the checksum matches.
class ContainerReader {
 public:
  ContainerReader(const std::string& path, const ContainerKind& kind, std::uint32_t version);
  const std::string& header() const { return header_; }
  // The payload's length, known before any of it is read.
  std::uint64_t payload_bytes() const { return payload_bytes_; }
  // Throws InputError (truncated, or trailing bytes) unless the payload is `bytes` long, as the
  // header implies: call it before allocating what the payload fills.
  void ExpectPayloadBytes(std::uint64_t bytes) const;
  // What is left of the payload: check a length read from the file against it before
  // allocating for it.
  std::uint64_t remaining_bytes() const { return payload_bytes_ - read_bytes_; }
  void Read(void* data, std::size_t bytes);
  void Close();

 private:
  std::string path_;
  std::ifstream in_;
  std::string header_;
  std::uint64_t payload_bytes_ = 0;
  std::uint64_t read_bytes_ = 0;
  ContainerChecksum checksum_;
};

}  // namespace rayset

#include "rayset/core/io/binary_container.h"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "rayset/core/error.h"

namespace rayset {
namespace {

constexpr std::uint64_t kFnvPrime = 0x100000001b3ull;

}  // namespace

void ContainerChecksum::Add(const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  // Finish the pending word first, then whole words straight from the input.
  while (pending_bytes_ > 0 && pending_bytes_ < 8 && bytes > 0) {
    pending_[pending_bytes_++] = *p++;
    --bytes;
  }
  if (pending_bytes_ == 8) {
    hash_ = (hash_ ^ LoadLittleEndian<std::uint64_t>(pending_)) * kFnvPrime;
    pending_bytes_ = 0;
  }
  std::size_t n = 0;
  for (; n + 8 <= bytes; n += 8)
    hash_ = (hash_ ^ LoadLittleEndian<std::uint64_t>(p + n)) * kFnvPrime;
  for (; n < bytes; ++n) pending_[pending_bytes_++] = p[n];
}

std::uint64_t ContainerChecksum::value() const {
  std::uint64_t hash = hash_;
  for (int n = 0; n < pending_bytes_; ++n) hash = (hash ^ pending_[n]) * kFnvPrime;
  return hash;
}

bool HasContainerMagic(const std::string& path, const ContainerKind& kind) {
  std::ifstream in(path, std::ios::binary);
  std::array<char, 8> magic{};
  in.read(magic.data(), magic.size());
  return bool(in) && magic == kind.magic;
}

ContainerWriter::ContainerWriter(const std::string& path, const ContainerKind& kind,
                                 std::uint32_t version, const std::string& header)
    : file_(path), out_(file_.OpenStream()) {
  unsigned char preamble[kContainerPreambleBytes] = {};
  std::memcpy(preamble, kind.magic.data(), 8);
  StoreLittleEndian<std::uint32_t>(version, preamble + 8);
  StoreLittleEndian<std::uint64_t>(header.size(), preamble + 16);
  Write(preamble, sizeof(preamble));
  Write(header.data(), header.size());
}

void ContainerWriter::Write(const void* data, std::size_t bytes) {
  checksum_.Add(data, bytes);
  out_.write(static_cast<const char*>(data), std::streamsize(bytes));
}

void ContainerWriter::Close() {
  unsigned char trailer[8];
  StoreLittleEndian<std::uint64_t>(checksum_.value(), trailer);
  out_.write(reinterpret_cast<const char*>(trailer), 8);
  file_.Commit();
}

ContainerReader::ContainerReader(const std::string& path, const ContainerKind& kind,
                                 std::uint32_t version)
    : path_(path) {
  std::error_code error;
  CheckInput(std::filesystem::is_regular_file(path, error), "cannot read '{}': no such file", path);
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, error);
  CheckInput(!error, "cannot read the size of '{}': {}", path, error.message());
  in_.open(path, std::ios::binary);
  CheckInput(bool(in_), "cannot open '{}'", path);
  unsigned char preamble[kContainerPreambleBytes] = {};
  in_.read(reinterpret_cast<char*>(preamble),
           std::streamsize(std::min<std::uintmax_t>(file_bytes, kContainerPreambleBytes)));
  CheckInput(file_bytes >= 8 && std::memcmp(preamble, kind.magic.data(), 8) == 0,
             "'{}' is not {} (wrong magic bytes)", path, kind.name);
  CheckInput(file_bytes >= kContainerPreambleBytes + 8,
             "'{}' is truncated ({} bytes, not even a preamble and a checksum)", path, file_bytes);
  const auto file_version = LoadLittleEndian<std::uint32_t>(preamble + 8);
  CheckInput(file_version == version, "'{}' is {} of version {}; this build reads version {}", path,
             kind.name, file_version, version);
  const auto header_bytes = LoadLittleEndian<std::uint64_t>(preamble + 16);
  CheckInput(header_bytes <= kMaxContainerHeaderBytes &&
                 header_bytes <= file_bytes - kContainerPreambleBytes - 8,
             "'{}' is truncated (a header of {} bytes in a file of {})", path, header_bytes,
             file_bytes);
  header_.resize(header_bytes);
  in_.read(header_.data(), std::streamsize(header_bytes));
  CheckInput(bool(in_), "cannot read the header of '{}'", path);
  checksum_.Add(preamble, kContainerPreambleBytes);
  checksum_.Add(header_.data(), header_.size());
  payload_bytes_ = file_bytes - kContainerPreambleBytes - header_bytes - 8;
}

void ContainerReader::ExpectPayloadBytes(std::uint64_t bytes) const {
  CheckInput(payload_bytes_ >= bytes,
             "'{}' is truncated: {} payload bytes where its header implies {}", path_,
             payload_bytes_, bytes);
  CheckInput(payload_bytes_ == bytes,
             "'{}' is corrupt: {} payload bytes where its header implies {} (trailing bytes)",
             path_, payload_bytes_, bytes);
}

void ContainerReader::Read(void* data, std::size_t bytes) {
  CheckInput(bytes <= payload_bytes_ - read_bytes_, "'{}' is corrupt: its payload ends early",
             path_);
  in_.read(static_cast<char*>(data), std::streamsize(bytes));
  CheckInput(bool(in_), "cannot read '{}' to its end", path_);
  checksum_.Add(data, bytes);
  read_bytes_ += bytes;
}

void ContainerReader::Close() {
  CheckInput(read_bytes_ == payload_bytes_, "'{}' is corrupt: {} payload bytes left over", path_,
             payload_bytes_ - read_bytes_);
  unsigned char trailer[8];
  in_.read(reinterpret_cast<char*>(trailer), 8);
  CheckInput(bool(in_), "cannot read '{}' to its end", path_);
  CheckInput(LoadLittleEndian<std::uint64_t>(trailer) == checksum_.value(),
             "'{}' is corrupt: its checksum does not match", path_);
}

}  // namespace rayset

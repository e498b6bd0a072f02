#include "rayset/raysets/rayset_file.h"

#include <array>
#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/atomic_file.h"
#include "rayset/raysets/factory.h"

namespace rayset::raysets {
namespace {

constexpr std::array<char, 8> kMagic = {'\x89', 'R', 'A', 'Y', 'S', 'E', 'T', '\n'};
// Magic, version and header length.
constexpr std::uint64_t kPreambleBytes = 8 + 4 + 8;
// A bound on the JSON header, far beyond any real one, so that a corrupt length is an error.
constexpr std::uint64_t kMaxHeaderBytes = std::uint64_t(1) << 26;

template <typename T>
T FromLittleEndian(const unsigned char* bytes) {
  T value = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) value |= T(bytes[i]) << (8 * i);
  return value;
}

template <typename T>
void AppendLittleEndian(T value, std::string* out) {
  for (std::size_t i = 0; i < sizeof(T); ++i) out->push_back(char((value >> (8 * i)) & 0xff));
}

// float32 arrays are stored little-endian: swap on a big-endian host.
void SwapBytes(std::vector<float>* values) {
  for (float& v : *values) {
    auto bits = std::bit_cast<std::uint32_t>(v);
    bits = (bits >> 24) | ((bits >> 8) & 0xff00) | ((bits << 8) & 0xff0000) | (bits << 24);
    v = std::bit_cast<float>(bits);
  }
}

void WriteFloats(const std::vector<float>& values, std::ofstream& out) {
  if constexpr (std::endian::native == std::endian::big) {
    std::vector<float> swapped = values;
    SwapBytes(&swapped);
    out.write(reinterpret_cast<const char*>(swapped.data()),
              std::streamsize(swapped.size() * sizeof(float)));
  } else {
    out.write(reinterpret_cast<const char*>(values.data()),
              std::streamsize(values.size() * sizeof(float)));
  }
}

std::string ChannelList(const std::vector<RaysetFileChannel>& channels) {
  std::string list;
  for (const RaysetFileChannel& c : channels)
    list += (list.empty() ? "" : ", ") + c.name + " (" + std::to_string(c.components) + ")";
  return list.empty() ? "none" : list;
}

// Checks the JSON header and fills `info`'s rayset, sample count and channels.
void CheckHeader(const std::string& path, const nlohmann::json& header, RaysetFileInfo* info_out) {
  RaysetFileInfo& info = *info_out;
  try {
    CheckInput(header.is_object() && header.contains("rayset") && header.contains("samples") &&
                   header.contains("channels"),
               "{}: rayset container header needs 'rayset', 'samples' and 'channels'", path);
    CheckInput(
        header.value("sample_type", "") == "float32" && header.value("byte_order", "") == "little",
        "{}: rayset container header must declare sample_type float32, byte_order little", path);
    try {
      info.rayset = FromJson(header.at("rayset"));
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", path, e.what()));
    }
    CheckInput(header.at("samples").is_number_integer(), "{}: 'samples' must be an integer", path);
    info.num_samples = header.at("samples").get<std::int64_t>();
    CheckInput(info.num_samples == info.rayset->lattice().size(),
               "{}: header announces {} samples, the {} lattice has {}", path, info.num_samples,
               info.rayset->type(), info.rayset->lattice().size());

    CheckInput(header.at("channels").is_array(), "{}: 'channels' must be an array", path);
    std::set<std::string> names;
    for (const nlohmann::json& c : header.at("channels")) {
      CheckInput(c.is_object() && c.contains("name") && c.at("name").is_string() &&
                     c.contains("components") && c.at("components").is_number_integer(),
                 "{}: each channel needs a string 'name' and an integer 'components'", path);
      RaysetFileChannel channel{c.at("name").get<std::string>(), 0};
      const std::int64_t components = c.at("components").get<std::int64_t>();
      CheckInput(components >= 1 && components <= 1024,
                 "{}: channel '{}' has {} components, expected 1 to 1024", path, channel.name,
                 components);
      CheckInput(names.insert(channel.name).second, "{}: channel '{}' appears twice", path,
                 channel.name);
      channel.components = int(components);
      info.channels.push_back(channel);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: ill-typed rayset container header: {}", path, e.what()));
  }
}

// Parses and checks the header; `file_bytes` is the file's size.
RaysetFileInfo ParseHeader(const std::string& path, std::ifstream& in, std::uint64_t file_bytes) {
  CheckInput(file_bytes >= kPreambleBytes, "{}: truncated rayset container ({} bytes)", path,
             file_bytes);
  std::array<unsigned char, kPreambleBytes> preamble;
  in.read(reinterpret_cast<char*>(preamble.data()), preamble.size());
  CheckInput(bool(in), "{}: cannot read the rayset container's preamble", path);
  CheckInput(std::memcmp(preamble.data(), kMagic.data(), kMagic.size()) == 0,
             "{}: not a rayset container (wrong magic bytes)", path);
  RaysetFileInfo info;
  info.version = FromLittleEndian<std::uint32_t>(preamble.data() + 8);
  CheckInput(info.version == kRaysetFileVersion,
             "{}: rayset container version {} is not supported (this build reads version {})", path,
             info.version, kRaysetFileVersion);
  const auto header_bytes = FromLittleEndian<std::uint64_t>(preamble.data() + 12);
  CheckInput(header_bytes <= kMaxHeaderBytes && kPreambleBytes + header_bytes <= file_bytes,
             "{}: truncated rayset container (header of {} bytes, file of {})", path, header_bytes,
             file_bytes);
  std::string text(header_bytes, '\0');
  in.read(text.data(), std::streamsize(header_bytes));
  CheckInput(bool(in), "{}: cannot read the rayset container's header", path);

  nlohmann::json header;
  try {
    header = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: malformed rayset container header: {}", path, e.what()));
  }
  CheckHeader(path, header, &info);
  info.data_offset = kPreambleBytes + header_bytes;
  // Each product is below 2^52 (ReadLattice bounds the samples, CheckHeader the components);
  // summing stops once past the file's size, so nothing overflows.
  std::uint64_t data_bytes = 0;
  for (const RaysetFileChannel& channel : info.channels) {
    if (data_bytes > file_bytes) break;
    data_bytes +=
        std::uint64_t(info.num_samples) * std::uint64_t(channel.components) * sizeof(float);
  }
  const std::uint64_t expected = info.data_offset + data_bytes;
  CheckInput(file_bytes >= expected,
             "{}: truncated rayset container: {} bytes, the header announces {} ({} samples of {})",
             path, file_bytes, expected, info.num_samples, ChannelList(info.channels));
  CheckInput(file_bytes == expected,
             "{}: rayset container has {} bytes after its data (the header announces {} bytes)",
             path, file_bytes - expected, expected);
  return info;
}

std::uint64_t FileBytes(const std::string& path) {
  std::error_code error;
  CheckInput(std::filesystem::is_regular_file(path, error), "{}: no such file", path);
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  CheckInput(!error, "{}: cannot read its size: {}", path, error.message());
  return bytes;
}

}  // namespace

bool HasRaysetFileMagic(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<char, kMagic.size()> magic{};
  in.read(magic.data(), magic.size());
  return bool(in) && magic == kMagic;
}

RaysetFileInfo ReadRaysetFileInfo(const std::string& path) {
  const std::uint64_t bytes = FileBytes(path);
  std::ifstream in(path, std::ios::binary);
  CheckInput(bool(in), "{}: cannot open", path);
  return ParseHeader(path, in, bytes);
}

RaysetFile ReadRaysetFile(const std::string& path) {
  const std::uint64_t bytes = FileBytes(path);
  std::ifstream in(path, std::ios::binary);
  CheckInput(bool(in), "{}: cannot open", path);
  RaysetFileInfo info = ParseHeader(path, in, bytes);
  RaysetFile file{std::move(info.rayset), AttributeStore(info.num_samples)};
  for (const RaysetFileChannel& channel : info.channels) {
    AttributeChannel& values = file.attributes.Add(channel.name, channel.components);
    in.read(reinterpret_cast<char*>(values.values.data()),
            std::streamsize(values.values.size() * sizeof(float)));
    CheckInput(bool(in), "{}: cannot read channel '{}'", path, channel.name);
    if constexpr (std::endian::native == std::endian::big) SwapBytes(&values.values);
  }
  return file;
}

void WriteRaysetFile(const std::string& path, const Rayset& rayset,
                     const AttributeStore& attributes) {
  CheckInput(attributes.num_samples() == rayset.lattice().size(),
             "{}: attributes hold {} samples, the {} lattice has {}", path,
             attributes.num_samples(), rayset.type(), rayset.lattice().size());
  nlohmann::json channels = nlohmann::json::array();
  for (const AttributeChannel& c : attributes.channels()) {
    CheckInput(c.values.size() == std::size_t(attributes.num_samples()) * c.components,
               "{}: channel '{}' holds {} values, expected {} samples × {}", path, c.name,
               c.values.size(), attributes.num_samples(), c.components);
    channels.push_back({{"name", c.name}, {"components", c.components}});
  }
  const nlohmann::json header = {{"rayset", rayset.ToJson()},
                                 {"samples", attributes.num_samples()},
                                 {"channels", channels},
                                 {"sample_type", "float32"},
                                 {"byte_order", "little"}};
  std::string text = header.dump();
  text.append((8 - (kPreambleBytes + text.size()) % 8) % 8, ' ');

  std::string preamble(kMagic.begin(), kMagic.end());
  AppendLittleEndian<std::uint32_t>(kRaysetFileVersion, &preamble);
  AppendLittleEndian<std::uint64_t>(text.size(), &preamble);
  AtomicFile file(path);
  std::ofstream& out = file.OpenStream();
  out.write(preamble.data(), std::streamsize(preamble.size()));
  out.write(text.data(), std::streamsize(text.size()));
  for (const AttributeChannel& c : attributes.channels()) WriteFloats(c.values, out);
  file.Commit();
}

}  // namespace rayset::raysets

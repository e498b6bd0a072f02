#include "rayset/raysets/rayset_file.h"

#include <bit>
#include <set>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/binary_container.h"
#include "rayset/raysets/factory.h"

namespace rayset::raysets {
namespace {

constexpr ContainerKind kRaysetKind = {{'\x89', 'R', 'A', 'Y', 'S', 'E', 'T', '\n'},
                                       "a rayset container"};

// float32 arrays are stored little-endian: swap on a big-endian host.
void SwapBytes(std::vector<float>* values) {
  for (float& v : *values) {
    auto bits = std::bit_cast<std::uint32_t>(v);
    bits = (bits >> 24) | ((bits >> 8) & 0xff00) | ((bits << 8) & 0xff0000) | (bits << 24);
    v = std::bit_cast<float>(bits);
  }
}

void WriteFloats(const std::vector<float>& values, ContainerWriter& out) {
  if constexpr (std::endian::native == std::endian::big) {
    std::vector<float> swapped = values;
    SwapBytes(&swapped);
    out.Write(swapped.data(), swapped.size() * sizeof(float));
  } else {
    out.Write(values.data(), values.size() * sizeof(float));
  }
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

// Parses and checks the header and the payload's length.
RaysetFileInfo ParseHeader(const std::string& path, const ContainerReader& in) {
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(in.header());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: malformed rayset container header: {}", path, e.what()));
  }
  RaysetFileInfo info;
  info.version = kRaysetFileVersion;
  CheckHeader(path, header, &info);
  info.data_offset = kContainerPreambleBytes + in.header().size();
  // Each product is below 2^52 (ReadLattice bounds the samples, CheckHeader the components);
  // summing stops once past the payload's size, so nothing overflows.
  std::uint64_t data_bytes = 0;
  for (const RaysetFileChannel& channel : info.channels) {
    if (data_bytes > in.payload_bytes()) break;
    data_bytes +=
        std::uint64_t(info.num_samples) * std::uint64_t(channel.components) * sizeof(float);
  }
  in.ExpectPayloadBytes(data_bytes);
  return info;
}

}  // namespace

bool HasRaysetFileMagic(const std::string& path) { return HasContainerMagic(path, kRaysetKind); }

RaysetFileInfo ReadRaysetFileInfo(const std::string& path) {
  const ContainerReader in(path, kRaysetKind, kRaysetFileVersion);
  return ParseHeader(path, in);
}

RaysetFile ReadRaysetFile(const std::string& path) {
  ContainerReader in(path, kRaysetKind, kRaysetFileVersion);
  RaysetFileInfo info = ParseHeader(path, in);
  RaysetFile file{std::move(info.rayset), AttributeStore(info.num_samples)};
  for (const RaysetFileChannel& channel : info.channels) {
    AttributeChannel& values = file.attributes.Add(channel.name, channel.components);
    in.Read(values.values.data(), values.values.size() * sizeof(float));
    if constexpr (std::endian::native == std::endian::big) SwapBytes(&values.values);
  }
  in.Close();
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
  text.append((8 - (kContainerPreambleBytes + text.size()) % 8) % 8, ' ');
  ContainerWriter out(path, kRaysetKind, kRaysetFileVersion, text);
  for (const AttributeChannel& c : attributes.channels()) WriteFloats(c.values, out);
  out.Close();
}

}  // namespace rayset::raysets

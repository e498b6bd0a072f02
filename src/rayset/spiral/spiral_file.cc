#include "rayset/spiral/spiral_file.h"

#include <cstring>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/atomic_file.h"
#include "rayset/spiral/spiral_compress.h"

namespace rayset::spiral {
namespace {

constexpr char kMagic[8] = {'R', 'S', 'S', 'P', 'I', 'R', 'A', 'L'};

std::uint64_t Fnv1a(const std::vector<std::uint8_t>& bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (std::uint8_t b : bytes) {
    hash ^= b;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

template <typename T>
void Append(std::vector<std::uint8_t>* out, T value) {
  for (std::size_t i = 0; i < sizeof(T); ++i) out->push_back(std::uint8_t(value >> (8 * i)));
}

template <typename T>
T Load(const std::vector<std::uint8_t>& in, std::size_t at) {
  T value = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) value |= T(in[at + i]) << (8 * i);
  return value;
}

VdEncoding EncodingFromString(const std::string& name, const std::string& path) {
  for (VdEncoding e : {VdEncoding::kRaw, VdEncoding::kPalette, VdEncoding::kVq})
    if (name == ToString(e)) return e;
  throw InputError(fmt::format("{}: unknown view-dependent encoding '{}'", path, name));
}

// Reads consecutive slices of the payload, failing on overrun.
class PayloadReader {
 public:
  PayloadReader(const std::vector<std::uint8_t>& payload, const std::string& path)
      : payload_(payload), path_(path) {}
  std::vector<std::uint8_t> Take(std::uint64_t count) {
    CheckInput(count <= payload_.size() - at_, "{}: payload ends early (corrupt file)", path_);
    std::vector<std::uint8_t> out(payload_.begin() + std::ptrdiff_t(at_),
                                  payload_.begin() + std::ptrdiff_t(at_ + count));
    at_ += count;
    return out;
  }
  bool done() const { return at_ == payload_.size(); }

 private:
  const std::vector<std::uint8_t>& payload_;
  const std::string& path_;
  std::size_t at_ = 0;
};

}  // namespace

void WriteSpiralFile(const std::string& path, const SpiralObject& object) {
  nlohmann::json header = {{"format", "rayset.spiral"},
                           {"version", kSpiralFileVersion},
                           {"zero_rgb", object.zero_rgb},
                           {"textures", nlohmann::json::array()}};
  std::vector<std::uint8_t> payload;
  for (const SpiralTextureData& texture : object.textures) {
    const LayeredDepthImage& ldi = texture.ldi;
    nlohmann::json ldi_node = {{"max_depth_m", ldi.max_depth_m}, {"layers", ldi.num_layers()}};
    if (ldi.centre_local) {
      ldi_node["centre_local"] = {ldi.centre_local->x(), ldi.centre_local->y(),
                                  ldi.centre_local->z()};
    }
    header["textures"].push_back({{"rayset", texture.geometry.ToJson()},
                                  {"ldi", ldi_node},
                                  {"view_dependent",
                                   {{"encoding", ToString(texture.code.encoding)},
                                    {"codebook_bytes", texture.code.codebook.size()}}}});
    for (std::size_t p = 0; p + 1 < ldi.offsets.size(); ++p)
      payload.push_back(std::uint8_t(ldi.offsets[p + 1] - ldi.offsets[p]));
    payload.insert(payload.end(), ldi.depth_code.begin(), ldi.depth_code.end());
    payload.insert(payload.end(), ldi.rgb.begin(), ldi.rgb.end());
    payload.insert(payload.end(), texture.code.codebook.begin(), texture.code.codebook.end());
    for (const std::vector<std::uint8_t>& image : texture.code.data)
      payload.insert(payload.end(), image.begin(), image.end());
  }
  const std::string text = header.dump();
  std::vector<std::uint8_t> file(kMagic, kMagic + 8);
  Append<std::uint32_t>(&file, kSpiralFileVersion);
  Append<std::uint64_t>(&file, text.size());
  file.insert(file.end(), text.begin(), text.end());
  Append<std::uint64_t>(&file, payload.size());
  file.insert(file.end(), payload.begin(), payload.end());
  Append<std::uint64_t>(&file, Fnv1a(payload));
  AtomicFile output(path);
  output.OpenStream().write(reinterpret_cast<const char*>(file.data()),
                            std::streamsize(file.size()));
  output.Commit();
}

SpiralObject ReadSpiralFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  CheckInput(in.good(), "{}: cannot open", path);
  const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)),
                                       std::istreambuf_iterator<char>());
  CheckInput(file.size() >= 20 && std::memcmp(file.data(), kMagic, 8) == 0,
             "{}: not a .spiral file (no RSSPIRAL signature)", path);
  const std::uint32_t version = Load<std::uint32_t>(file, 8);
  CheckInput(version == kSpiralFileVersion, "{}: .spiral version {} is not supported (this is {})",
             path, version, kSpiralFileVersion);
  const std::uint64_t header_bytes = Load<std::uint64_t>(file, 12);
  CheckInput(header_bytes <= file.size() - 20 && file.size() - 20 - header_bytes >= 16,
             "{}: truncated .spiral file (header of {} bytes in a {}-byte file)", path,
             header_bytes, file.size());
  const std::size_t payload_at = 20 + header_bytes + 8;
  const std::uint64_t payload_bytes = Load<std::uint64_t>(file, 20 + header_bytes);
  CheckInput(payload_bytes == file.size() - payload_at - 8,
             "{}: truncated or padded .spiral file (payload of {} bytes, {} present)", path,
             payload_bytes, file.size() - payload_at - 8);
  const std::vector<std::uint8_t> payload(file.begin() + std::ptrdiff_t(payload_at),
                                          file.end() - 8);
  CheckInput(Fnv1a(payload) == Load<std::uint64_t>(file, file.size() - 8),
             "{}: corrupt .spiral file (checksum mismatch)", path);
  nlohmann::json header;
  try {
    header =
        nlohmann::json::parse(file.begin() + 20, file.begin() + 20 + std::ptrdiff_t(header_bytes));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: corrupt .spiral header: {}", path, e.what()));
  }
  SpiralObject object;
  PayloadReader reader(payload, path);
  try {
    CheckInput(header.value("format", "") == "rayset.spiral" && header["textures"].is_array(),
               "{}: header is not a rayset.spiral header", path);
    object.zero_rgb = header.at("zero_rgb").get<std::array<std::uint8_t, 3>>();
    for (const nlohmann::json& node : header["textures"]) {
      SpiralTextureData texture{raysets::SpiralTexture::FromJson(node.at("rayset")), {}, {}, {}};
      const raysets::SpiralTexture& geometry = texture.geometry;
      LayeredDepthImage& ldi = texture.ldi;
      ldi.width = geometry.width_px();
      ldi.height = geometry.height_px();
      ldi.max_depth_m = node.at("ldi").at("max_depth_m").get<double>();
      if (node.at("ldi").contains("centre_local")) {
        const auto centre = node.at("ldi").at("centre_local").get<std::array<double, 3>>();
        ldi.centre_local = Vec3(centre[0], centre[1], centre[2]);
      }
      const std::int64_t layers = node.at("ldi").at("layers").get<std::int64_t>();
      CheckInput(layers >= 0, "{}: negative layer count", path);
      const std::vector<std::uint8_t> counts = reader.Take(std::uint64_t(ldi.width) * ldi.height);
      ldi.offsets.assign(counts.size() + 1, 0);
      for (std::size_t p = 0; p < counts.size(); ++p)
        ldi.offsets[p + 1] = ldi.offsets[p] + counts[p];
      CheckInput(ldi.offsets.back() == layers, "{}: layer counts add up to {}, not {}", path,
                 ldi.offsets.back(), layers);
      ldi.depth_code = reader.Take(layers);
      ldi.rgb = reader.Take(3 * layers);
      ldi.Check();
      const nlohmann::json& vd = node.at("view_dependent");
      texture.code.encoding = EncodingFromString(vd.at("encoding").get<std::string>(), path);
      texture.code.codebook = reader.Take(vd.at("codebook_bytes").get<std::uint64_t>());
      std::vector<int> widths, heights;
      for (int q = 0; q < geometry.directions().count(); ++q) {
        const int w = geometry.ImageWidth(q), h = geometry.ImageHeight(q);
        widths.push_back(w);
        heights.push_back(h);
        const std::uint64_t bytes = texture.code.encoding == VdEncoding::kRaw
                                        ? std::uint64_t(w) * h * 3
                                    : texture.code.encoding == VdEncoding::kPalette
                                        ? std::uint64_t(w) * h
                                        : std::uint64_t((w + 1) / 2) * ((h + 1) / 2);
        texture.code.data.push_back(reader.Take(bytes));
      }
      texture.vd = Decode(texture.code, widths, heights);
      object.textures.push_back(std::move(texture));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: malformed .spiral header: {}", path, e.what()));
  }
  CheckInput(reader.done(), "{}: {} bytes of payload left over (corrupt file)", path,
             payload.size());
  CheckInput(!object.textures.empty(), "{}: holds no spiral textures", path);
  return object;
}

}  // namespace rayset::spiral

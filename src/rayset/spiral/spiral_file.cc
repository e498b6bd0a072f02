#include "rayset/spiral/spiral_file.h"

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/binary_container.h"
#include "rayset/spiral/spiral_compress.h"

namespace rayset::spiral {
namespace {

constexpr ContainerKind kSpiralKind = {{'R', 'S', 'S', 'P', 'I', 'R', 'A', 'L'}, "a .spiral file"};

VdEncoding EncodingFromString(const std::string& name, const std::string& path) {
  for (VdEncoding e : {VdEncoding::kRaw, VdEncoding::kPalette, VdEncoding::kVq})
    if (name == ToString(e)) return e;
  throw InputError(fmt::format("{}: unknown view-dependent encoding '{}'", path, name));
}

// The next `count` bytes of the payload, checked against what is left before allocating.
std::vector<std::uint8_t> Take(ContainerReader& in, std::uint64_t count, const std::string& path) {
  CheckInput(count <= in.remaining_bytes(),
             "{}: truncated or corrupt .spiral file (its payload ends early)", path);
  std::vector<std::uint8_t> out(count);
  in.Read(out.data(), out.size());
  return out;
}

}  // namespace

void WriteSpiralFile(const std::string& path, const SpiralObject& object) {
  nlohmann::json header = {{"format", "rayset.spiral"},
                           {"version", kSpiralFileVersion},
                           {"zero_rgb", object.zero_rgb},
                           {"textures", nlohmann::json::array()}};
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
  }
  ContainerWriter out(path, kSpiralKind, kSpiralFileVersion, header.dump());
  for (const SpiralTextureData& texture : object.textures) {
    const LayeredDepthImage& ldi = texture.ldi;
    std::vector<std::uint8_t> counts(ldi.offsets.size() - 1);
    for (std::size_t p = 0; p + 1 < ldi.offsets.size(); ++p)
      counts[p] = std::uint8_t(ldi.offsets[p + 1] - ldi.offsets[p]);
    out.Write(counts.data(), counts.size());
    // Depth codes little-endian, two bytes each.
    std::vector<std::uint8_t> depths(2 * ldi.depth_code.size());
    for (std::size_t l = 0; l < ldi.depth_code.size(); ++l) {
      depths[2 * l] = std::uint8_t(ldi.depth_code[l] & 0xff);
      depths[2 * l + 1] = std::uint8_t(ldi.depth_code[l] >> 8);
    }
    out.Write(depths.data(), depths.size());
    out.Write(ldi.rgb.data(), ldi.rgb.size());
    out.Write(texture.code.codebook.data(), texture.code.codebook.size());
    for (const std::vector<std::uint8_t>& image : texture.code.data)
      out.Write(image.data(), image.size());
  }
  out.Close();
}

SpiralObject ReadSpiralFile(const std::string& path) {
  ContainerReader in(path, kSpiralKind, kSpiralFileVersion);
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(in.header());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: corrupt .spiral header: {}", path, e.what()));
  }
  SpiralObject object;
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
      const std::vector<std::uint8_t> counts =
          Take(in, std::uint64_t(ldi.width) * ldi.height, path);
      ldi.offsets.assign(counts.size() + 1, 0);
      for (std::size_t p = 0; p < counts.size(); ++p)
        ldi.offsets[p + 1] = ldi.offsets[p] + counts[p];
      CheckInput(ldi.offsets.back() == layers, "{}: layer counts add up to {}, not {}", path,
                 ldi.offsets.back(), layers);
      const std::vector<std::uint8_t> depths = Take(in, 2 * std::uint64_t(layers), path);
      ldi.depth_code.resize(std::size_t(layers));
      for (std::size_t l = 0; l < ldi.depth_code.size(); ++l)
        ldi.depth_code[l] = std::uint16_t(depths[2 * l] | depths[2 * l + 1] << 8);
      ldi.rgb = Take(in, 3 * layers, path);
      ldi.Check();
      const nlohmann::json& vd = node.at("view_dependent");
      texture.code.encoding = EncodingFromString(vd.at("encoding").get<std::string>(), path);
      texture.code.codebook = Take(in, vd.at("codebook_bytes").get<std::uint64_t>(), path);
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
        texture.code.data.push_back(Take(in, bytes, path));
      }
      texture.vd = Decode(texture.code, widths, heights);
      object.textures.push_back(std::move(texture));
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: malformed .spiral header: {}", path, e.what()));
  }
  in.Close();
  CheckInput(!object.textures.empty(), "{}: holds no spiral textures", path);
  return object;
}

}  // namespace rayset::spiral

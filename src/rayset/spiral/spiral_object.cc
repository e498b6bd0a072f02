#include "rayset/spiral/spiral_object.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "rayset/core/error.h"

namespace rayset::spiral {

std::uint16_t LayeredDepthImage::Quantise(double depth_m) const {
  return std::uint16_t(
      std::clamp(std::floor(depth_m / max_depth_m * kDepthCodes), 0.0, double(kDepthCodes - 1)));
}

Vec2 LayeredDepthImage::ImagePoint(const Vec3& local) const {
  if (!centre_local) return local.head<2>();
  const Vec3& centre = *centre_local;
  const double scale = centre.z() / (centre.z() - local.z());
  return centre.head<2>() + scale * (local.head<2>() - centre.head<2>());
}

void LayeredDepthImage::Check() const {
  CheckInput(width > 0 && height > 0 && std::isfinite(max_depth_m) && max_depth_m > 0,
             "layered depth image {}x{} with depth range {} m is invalid", width, height,
             max_depth_m);
  CheckInput(!centre_local || (centre_local->allFinite() && centre_local->z() > 0),
             "layered depth image: the centre of projection must lie in front of the rectangle");
  CheckInput(offsets.size() == std::size_t(width) * height + 1 && offsets.front() == 0 &&
                 offsets.back() == depth_code.size() && rgb.size() == 3 * depth_code.size(),
             "layered depth image {}x{}: layer tables do not fit together", width, height);
  for (std::size_t p = 0; p + 1 < offsets.size(); ++p) {
    CheckInput(offsets[p] <= offsets[p + 1], "layered depth image: pixel {} has a negative count",
               p);
  }
}

const char* ToString(VdEncoding encoding) {
  switch (encoding) {
    case VdEncoding::kRaw:
      return "raw";
    case VdEncoding::kPalette:
      return "palette";
    case VdEncoding::kVq:
      return "vq";
  }
  return "unknown";
}

std::int64_t VdCode::bytes() const {
  std::int64_t total = std::int64_t(codebook.size());
  for (const std::vector<std::uint8_t>& image : data) total += std::int64_t(image.size());
  return total;
}

std::int64_t SpiralObject::ViewIndependentBytes() const {
  std::int64_t total = 0;
  for (const SpiralTextureData& texture : textures) {
    total += std::int64_t(texture.ldi.width) * texture.ldi.height + 5 * texture.ldi.num_layers();
  }
  return total;
}

std::int64_t SpiralObject::ViewDependentBytes() const {
  std::int64_t total = 0;
  for (const SpiralTextureData& texture : textures) total += texture.code.bytes();
  return total;
}

SpiralTextureStats TextureStats(const raysets::SpiralTexture& geometry) {
  SpiralTextureStats stats;
  stats.min_image_width_px = std::numeric_limits<int>::max();
  stats.min_image_height_px = std::numeric_limits<int>::max();
  for (int q = 0; q < geometry.directions().count(); ++q) {
    stats.min_image_width_px = std::min(stats.min_image_width_px, geometry.ImageWidth(q));
    stats.min_image_height_px = std::min(stats.min_image_height_px, geometry.ImageHeight(q));
  }
  stats.samples = geometry.SampleCount();
  stats.two_plane_samples = raysets::TwoPlaneSampleCount(geometry.directions().k(),
                                                         geometry.width_px(), geometry.height_px());
  return stats;
}

std::vector<std::string> DescribeSpiralObject(const SpiralObject& object) {
  std::vector<std::string> lines;
  lines.push_back(fmt::format("zero-difference colour: {} {} {}", object.zero_rgb[0],
                              object.zero_rgb[1], object.zero_rgb[2]));
  double two_plane = 0;
  std::int64_t samples = 0;
  for (std::size_t t = 0; t < object.textures.size(); ++t) {
    const SpiralTextureData& texture = object.textures[t];
    const raysets::SpiralTexture& g = texture.geometry;
    const SpiralTextureStats stats = TextureStats(g);
    const Vec3 n = g.rectangle().normal();
    lines.push_back(fmt::format(
        "texture {}: normal ({:.3f}, {:.3f}, {:.3f}), {:.4g} x {:.4g} m, {}x{} px, k = {:.5g}, {} "
        "directions, images {}x{} .. {}x{}, {} view-dependent samples, {} layers (depth range "
        "{:.4g} m), view-dependent {} {:.1f} KB",
        t, n.x(), n.y(), n.z(), g.rectangle().a_axis.norm(), g.rectangle().b_axis.norm(),
        g.width_px(), g.height_px(), g.directions().k(), g.directions().count(),
        stats.min_image_width_px, stats.min_image_height_px, g.width_px(), g.height_px(),
        stats.samples, texture.ldi.num_layers(), texture.ldi.max_depth_m,
        ToString(texture.code.encoding), texture.code.bytes() / 1e3));
    samples += stats.samples;
    two_plane += stats.two_plane_samples;
  }
  lines.push_back(fmt::format(
      "total: view-independent {:.1f} KB, view-dependent {:.1f} KB; {} view-dependent samples, "
      "{:.0f} for two-plane light slabs of the same density (Eq. 4-12), ratio {:.3f}",
      object.ViewIndependentBytes() / 1e3, object.ViewDependentBytes() / 1e3, samples, two_plane,
      two_plane / double(samples)));
  return lines;
}

VdCode EncodeRaw(const std::vector<ImageU8>& images) {
  VdCode code;
  code.encoding = VdEncoding::kRaw;
  for (const ImageU8& image : images) {
    std::vector<std::uint8_t>& bytes = code.data.emplace_back();
    bytes.reserve(std::size_t(image.width()) * image.height() * 3);
    for (int y = 0; y < image.height(); ++y)
      bytes.insert(bytes.end(), image.row(y), image.row(y) + 3 * image.width());
  }
  return code;
}

}  // namespace rayset::spiral

#include "rayset/spiral/spiral_object.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rayset/core/error.h"

namespace rayset::spiral {

std::uint8_t LayeredDepthImage::Quantise(double depth_m) const {
  return std::uint8_t(std::clamp(std::floor(depth_m / max_depth_m * 256.0), 0.0, 255.0));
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
    total += std::int64_t(texture.ldi.width) * texture.ldi.height + 4 * texture.ldi.num_layers();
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

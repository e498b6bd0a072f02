#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rayset/core/image.h"
#include "rayset/raysets/spiral_texture.h"

namespace rayset::spiral {

// The view-independent component of a spiral texture (4.2.4): a layered depth image of the
// support rectangle, one pixel per perpendicular sample (M × N), in parallel projection along −z
// of the rectangle's frame or in perspective from a centre of projection in front of it. Each
// pixel holds the front-facing intersections of its ray with the object, in ascending depth, each
// with its depth below the rectangle's plane (−z) quantised to 16 bits over [0, max_depth_m] and
// its diffuse colour (8-bit sRGB). (The thesis quantises depth to 8 bits: 4 mm over a 1 m object,
// half a pixel of a view of it at 320 px, which moves the outline of the surface the renderer
// reconstructs by as much; 16 bits cost one byte more per layer.)
inline constexpr int kDepthCodes = 65536;
struct LayeredDepthImage {
  int width = 0;
  int height = 0;
  // Perspective projection: the centre in the rectangle's frame (z > 0); the ray of a pixel runs
  // from it through the pixel's centre on the rectangle. Unset: parallel projection.
  std::optional<Vec3> centre_local;
  // The depth range the codes span: code c stands for (c + 0.5) / kDepthCodes · max_depth_m.
  double max_depth_m = 1;
  // Layers of pixel p = x + y · width are [offsets[p], offsets[p + 1]); width · height + 1 entries.
  std::vector<std::uint32_t> offsets;
  std::vector<std::uint16_t> depth_code;
  // Three bytes (R, G, B) per layer.
  std::vector<std::uint8_t> rgb;

  int num_layers() const { return int(depth_code.size()); }
  // Where a point of the rectangle's frame (z <= 0) lies on the rectangle along its pixel ray:
  // (x, y) in metres of the rectangle's frame.
  Vec2 ImagePoint(const Vec3& local) const;
  double Depth(int layer) const {
    return (depth_code[layer] + 0.5) / double(kDepthCodes) * max_depth_m;
  }
  // The code of the interval holding `depth_m`, clamped to [0, kDepthCodes − 1].
  std::uint16_t Quantise(double depth_m) const;
  // Throws InputError when the arrays do not fit together.
  void Check() const;
};

// How the view-dependent images of a texture are stored (4.2.6).
enum class VdEncoding : std::uint8_t {
  kRaw = 0,      // 24-bit colour
  kPalette = 1,  // 256 colours: one byte per pixel and a 256 × RGB palette
  kVq = 2,       // 12-D vector quantisation: one byte per 2 × 2 block, 256 codewords of 12 bytes
};
const char* ToString(VdEncoding encoding);

// The stored form of the view-dependent images of one texture: for kRaw the pixels (RGB), for
// kPalette one index per pixel, for kVq one index per 2 × 2 block (images padded to even sizes by
// repeating the last row and column); the codebook holds 256 entries of 3 or 12 bytes.
struct VdCode {
  VdEncoding encoding = VdEncoding::kRaw;
  std::vector<std::uint8_t> codebook;
  std::vector<std::vector<std::uint8_t>> data;

  std::int64_t bytes() const;
};

// One spiral texture: its rays (raysets::SpiralTexture, Eq. 4-10), the layered depth image and,
// for every spiral direction q, the view-dependent image of ImageWidth(q) × ImageHeight(q)
// pixels: observed colour − diffuse colour + the object's zero-difference colour, clamped to
// [0, 255] (4.2.4). `vd` holds the decoded images the renderer reads; `code` their stored form.
struct SpiralTextureData {
  raysets::SpiralTexture geometry;
  LayeredDepthImage ldi;
  std::vector<ImageU8> vd;
  VdCode code;
};

// An object represented by spiral textures.
struct SpiralObject {
  // The colour added to every difference before it is clamped to 8 bits (4.2.4).
  std::array<std::uint8_t, 3> zero_rgb = {64, 64, 64};
  std::vector<SpiralTextureData> textures;

  // Bytes of the view-independent layers (2 depth + 3 colour bytes per layer, 1 count byte per
  // pixel) and of the stored view-dependent images.
  std::int64_t ViewIndependentBytes() const;
  std::int64_t ViewDependentBytes() const;
};

// What `rayset spiral info` reports of one texture beside its geometry: the smallest of its
// view-dependent images, its view-dependent samples (Eq. 4-10), and the samples a two-plane light
// slab of the same density would need (Eq. 4-12).
struct SpiralTextureStats {
  int min_image_width_px = 0;
  int min_image_height_px = 0;
  std::int64_t samples = 0;
  double two_plane_samples = 0;
};
SpiralTextureStats TextureStats(const raysets::SpiralTexture& geometry);

// What `rayset spiral info` prints of an object, one line each: the zero-difference colour; per
// texture its rectangle, resolution, directions, view-dependent images and samples, layers and
// storage; and the totals, with the samples two-plane light slabs of the same density would need
// and their ratio (Eq. 4-12).
std::vector<std::string> DescribeSpiralObject(const SpiralObject& object);

// The stored form of raw images (kRaw), to start from before compression.
VdCode EncodeRaw(const std::vector<ImageU8>& images);

}  // namespace rayset::spiral

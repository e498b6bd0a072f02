#include "rayset/spiral/spiral_file.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "rayset/core/error.h"
#include "rayset/spiral/spiral_compress.h"

namespace rayset::spiral {
namespace {

SpiralObject RandomObject(VdEncoding encoding) {
  std::mt19937 rng(11);
  SpiralObject object;
  object.zero_rgb = {50, 60, 70};
  for (int t = 0; t < 2; ++t) {
    const raysets::ParametricPlane rect{Vec3(0, 0, t), Vec3(1, 0, 0), Vec3(0, 0.5, 0)};
    SpiralTextureData texture{raysets::SpiralTexture(rect, 12, 7, 0.25), {}, {}, {}};
    LayeredDepthImage& ldi = texture.ldi;
    ldi.width = 12;
    ldi.height = 7;
    ldi.max_depth_m = 0.8;
    // The second texture's layered depth image is a perspective one.
    if (t == 1) ldi.centre_local = Vec3(0.4, 0.2, 1.5);
    ldi.offsets.push_back(0);
    for (int p = 0; p < 12 * 7; ++p) {
      const int layers = int(rng() % 3);
      for (int l = 0; l < layers; ++l) {
        ldi.depth_code.push_back(std::uint16_t(rng()));
        for (int c = 0; c < 3; ++c) ldi.rgb.push_back(std::uint8_t(rng()));
      }
      ldi.offsets.push_back(std::uint32_t(ldi.depth_code.size()));
    }
    for (int q = 0; q < texture.geometry.directions().count(); ++q) {
      ImageU8& image = texture.vd.emplace_back(texture.geometry.ImageWidth(q),
                                               texture.geometry.ImageHeight(q), 3);
      for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < 3 * image.width(); ++x) image.row(y)[x] = std::uint8_t(rng() % 8 * 30);
    }
    texture.code = encoding == VdEncoding::kRaw       ? EncodeRaw(texture.vd)
                   : encoding == VdEncoding::kPalette ? EncodePalette(texture.vd, {})
                                                      : EncodeVq(texture.vd, {});
    object.textures.push_back(std::move(texture));
  }
  return object;
}

std::vector<char> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void WriteBytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

TEST(SpiralFile, RoundTripsEveryEncoding) {
  const std::string path = ::testing::TempDir() + "/round_trip.spiral";
  for (VdEncoding encoding : {VdEncoding::kRaw, VdEncoding::kPalette, VdEncoding::kVq}) {
    const SpiralObject object = RandomObject(encoding);
    WriteSpiralFile(path, object);
    const SpiralObject back = ReadSpiralFile(path);
    EXPECT_EQ(back.zero_rgb, object.zero_rgb);
    ASSERT_EQ(back.textures.size(), object.textures.size());
    for (std::size_t t = 0; t < object.textures.size(); ++t) {
      const SpiralTextureData &a = object.textures[t], &b = back.textures[t];
      EXPECT_EQ(b.ldi.offsets, a.ldi.offsets);
      EXPECT_EQ(b.ldi.depth_code, a.ldi.depth_code);
      EXPECT_EQ(b.ldi.rgb, a.ldi.rgb);
      EXPECT_DOUBLE_EQ(b.ldi.max_depth_m, a.ldi.max_depth_m);
      EXPECT_EQ(b.ldi.centre_local, a.ldi.centre_local);
      EXPECT_EQ(b.code.encoding, encoding);
      EXPECT_EQ(b.code.codebook, a.code.codebook);
      EXPECT_EQ(b.code.data, a.code.data);
      EXPECT_EQ(b.vd.size(), a.vd.size());
      EXPECT_EQ(b.geometry.SampleCount(), a.geometry.SampleCount());
    }
    if (encoding == VdEncoding::kRaw) {
      // Raw images decode to the very pixels.
      const ImageU8& image = back.textures[1].vd[2];
      const ImageU8& original = object.textures[1].vd[2];
      for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < 3 * image.width(); ++x) EXPECT_EQ(image.row(y)[x], original.row(y)[x]);
    }
  }
  std::remove(path.c_str());
}

TEST(SpiralFile, RejectsForeignTruncatedAndCorruptFiles) {
  const std::string path = ::testing::TempDir() + "/bad.spiral";
  WriteSpiralFile(path, RandomObject(VdEncoding::kPalette));
  const std::vector<char> good = ReadBytes(path);
  EXPECT_THROW(ReadSpiralFile(path + ".missing"), InputError);
  WriteBytes(path, std::vector<char>(good.begin(), good.begin() + std::ptrdiff_t(good.size() / 2)));
  EXPECT_THROW(ReadSpiralFile(path), InputError);
  WriteBytes(path, std::vector<char>(good.begin(), good.begin() + 10));
  EXPECT_THROW(ReadSpiralFile(path), InputError);
  std::vector<char> foreign = good;
  foreign[0] = 'X';
  WriteBytes(path, foreign);
  EXPECT_THROW(ReadSpiralFile(path), InputError);
  std::vector<char> newer = good;
  newer[8] = 4;
  WriteBytes(path, newer);
  EXPECT_THROW(ReadSpiralFile(path), InputError);
  // Version 1 (its own checksum over the payload alone) and version 2 (8-bit depth codes) are
  // refused with a reason.
  for (const char version : {1, 2}) {
    std::vector<char> older = good;
    older[8] = version;
    WriteBytes(path, older);
    try {
      ReadSpiralFile(path);
      ADD_FAILURE() << "accepted a version " << int(version) << " file";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(
                    fmt::format("version {}; this build reads version 3", int(version))),
                std::string::npos)
          << e.what();
    }
  }
  std::vector<char> flipped = good;
  flipped[good.size() - 20] ^= 0x40;
  WriteBytes(path, flipped);
  EXPECT_THROW(ReadSpiralFile(path), InputError);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace rayset::spiral

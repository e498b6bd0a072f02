#include "rayset/core/io/image_io.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace rayset {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("rayset_image_io_test_" + name)).string();
}

TEST(ImageIoTest, PngRoundTripKeepsRgbOrder) {
  ImageU8 image(4, 2, 3);
  image.at(1, 0, 0) = 255;  // pure red at (1, 0)
  const std::string path = TempPath("rgb.png");
  WriteImage(path, image);
  const ImageU8 back = ReadImageRgb(path);
  EXPECT_EQ(back.at(1, 0, 0), 255);
  EXPECT_EQ(back.at(1, 0, 2), 0);
}

TEST(ImageIoTest, WritingLeavesTheImageUntouched) {
  ImageU8 image(2, 1, 3);
  image.at(0, 0, 0) = 200;  // red
  WriteImage(TempPath("untouched.png"), image);
  EXPECT_EQ(image.at(0, 0, 0), 200);
  EXPECT_EQ(image.at(0, 0, 2), 0);
}

TEST(ImageIoTest, SrgbConversionRoundTrips) {
  ImageU8 image(256, 1, 1);
  for (int v = 0; v < 256; ++v) image.at(v, 0) = std::uint8_t(v);
  const ImageF linear = Srgb8ToLinear(image);
  EXPECT_NEAR(linear.at(128, 0), 0.2158605, 1e-6);  // the sRGB curve's value at 128/255
  const ImageU8 back = LinearToSrgb8(linear);
  for (int v = 0; v < 256; ++v) EXPECT_EQ(back.at(v, 0), v);
}

TEST(ImageIoTest, RejectsMissingAndCorruptFiles) {
  EXPECT_THROW(ReadImageRgb(TempPath("missing.png")), InputError);
  const std::string corrupt = TempPath("corrupt.png");
  std::ofstream(corrupt) << "not a png";
  EXPECT_THROW(ReadImageRgb(corrupt), InputError);
}

}  // namespace
}  // namespace rayset

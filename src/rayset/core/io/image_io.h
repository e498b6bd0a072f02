#pragma once

#include <string>

#include "rayset/core/image.h"

namespace rayset {

// Colour images on disk are 8-bit sRGB (PNG, JPEG, anything OpenCV reads). In memory they are
// RGB, 3 channels (OpenCV's BGR order is converted here and nowhere else).
// Throws InputError naming the file when it is missing or not an image.
ImageU8 ReadImageRgb(const std::string& path);
// One channel: grey (8-bit), or as stored at 16 bits (Middlebury's and depth PNGs).
ImageU8 ReadImageGray(const std::string& path);
ImageU16 ReadImageU16(const std::string& path);

// Writes an RGB (3 channels) or grey (1) image; the format follows the extension. Throws
// InputError when the file cannot be written.
void WriteImage(const std::string& path, const ImageU8& image);
void WriteImage(const std::string& path, const ImageU16& image);

// Linear [0, 1] floats to 8-bit sRGB (core/srgb.h) and back (the scene renders in linear light).
ImageU8 LinearToSrgb8(const ImageF& linear);
ImageF Srgb8ToLinear(const ImageU8& srgb);

}  // namespace rayset

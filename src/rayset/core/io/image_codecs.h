#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

namespace rayset {

// PNG and JPEG, decoded and encoded here with libpng and libjpeg rather than through OpenCV's
// imgcodecs: that module loads GDAL, GDCM and about 130 shared libraries with it, 0.1 s before
// every command starts (docs/dependencies.md). Pixels are in RGB order; the conversions are
// those of cv::imread, so results are the same pixel for pixel.

// What a reader delivers: 8-bit RGB (grey is spread to three channels, alpha dropped, 16 bits
// cut to their high byte), 8-bit grey (colour is converted with weights 0.299, 0.587, 0.114),
// or grey at the file's own depth (CV_8U or CV_16U).
enum class PixelRequest { kRgb8, kGray8, kGrayAnyDepth };

// Decodes a whole file's bytes. Throws InputError, with libpng's or libjpeg's reason, for
// anything but a complete PNG / JPEG: a truncated or corrupt file is refused, not decoded as
// far as it goes.
cv::Mat DecodePng(const std::string& bytes, PixelRequest request);
cv::Mat DecodeJpeg(const std::string& bytes, PixelRequest request);

// `image`: CV_8U or CV_16U (PNG only), 1 or 3 channels in RGB order. PNGs are encoded as
// OpenCV encodes them by default (zlib level 1, the Sub filter, run-length matching); JPEGs at
// quality 95, as OpenCV's default. Throws InputError for another type.
std::string EncodePng(const cv::Mat& image);
std::string EncodeJpeg(const cv::Mat& image);

}  // namespace rayset

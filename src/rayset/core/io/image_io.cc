#include "rayset/core/io/image_io.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <span>
#include <system_error>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "rayset/core/io/atomic_file.h"
#include "rayset/core/io/image_codecs.h"
#include "rayset/core/io/image_integrity.h"
#include "rayset/core/io/opencv_media.h"
#include "rayset/core/srgb.h"

namespace rayset {
namespace {

std::string FileBytes(const std::string& path) {
  CheckInput(std::filesystem::is_regular_file(path), "{}: no such file", path);
  std::error_code error;
  std::string bytes(std::filesystem::file_size(path, error), '\0');
  std::ifstream file(path, std::ios::binary);
  file.read(bytes.data(), std::streamsize(bytes.size()));
  CheckInput(!error && file.gcount() == std::streamsize(bytes.size()), "{}: cannot read", path);
  // Checked here, so that the codec is handed only whole files of a bounded size.
  CheckImageFile(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()),
                 path);
  return bytes;
}

bool StartsWith(const std::string& bytes, std::string_view prefix) {
  return bytes.compare(0, prefix.size(), prefix) == 0;
}

// PNG and JPEG, told by their first bytes, are decoded here; other formats by OpenCV.
cv::Mat ReadMat(const std::string& path, PixelRequest request) {
  const std::string bytes = FileBytes(path);
  try {
    if (StartsWith(bytes, "\x89PNG")) return DecodePng(bytes, request);
    if (StartsWith(bytes, "\xFF\xD8\xFF")) return DecodeJpeg(bytes, request);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
  const int flags = request == PixelRequest::kRgb8    ? cv::IMREAD_COLOR
                    : request == PixelRequest::kGray8 ? cv::IMREAD_GRAYSCALE
                                                      : cv::IMREAD_ANYDEPTH;
  cv::Mat mat = LoadOpenCvMedia().read_image(path, flags);
  CheckInput(!mat.empty(), "{}: not a readable image", path);
  if (request == PixelRequest::kRgb8) cv::cvtColor(mat, mat, cv::COLOR_BGR2RGB);
  return mat;
}

std::string LowerExtension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return extension;
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  AtomicFile output(path);
  output.OpenStream().write(bytes.data(), std::streamsize(bytes.size()));
  output.Commit();
}

template <typename T>
void WriteMat(const std::string& path, const Image<T>& image) {
  CheckInput(image.channels() == 1 || image.channels() == 3,
             "{}: images are written with 1 or 3 channels, not {}", path, image.channels());
  CheckInput(!image.empty(), "{}: cannot write an empty image", path);
  const cv::Mat mat = ToMat(image);
  const std::string extension = LowerExtension(path);
  if (extension == ".png") return WriteBytes(path, EncodePng(mat));
  if (extension == ".jpg" || extension == ".jpeg") {
    CheckInput(mat.depth() == CV_8U, "{}: JPEGs hold 8-bit images", path);
    return WriteBytes(path, EncodeJpeg(mat));
  }
  // Another format: OpenCV's BGR order, converted into a new buffer (ToMat shares the
  // caller's pixels).
  cv::Mat bgr = mat;
  if (image.channels() == 3) cv::cvtColor(mat, bgr, cv::COLOR_RGB2BGR);
  AtomicFile output(path);
  std::string error;
  CheckInput(LoadOpenCvMedia().write_image(output.temp_path(), bgr, &error),
             "{}: cannot write image ({})", path, error);
  output.Commit();
}

float SrgbToLinear(float v) {
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

}  // namespace

ImageU8 ReadImageRgb(const std::string& path) {
  return FromMat<std::uint8_t>(ReadMat(path, PixelRequest::kRgb8));
}

ImageU8 ReadImageGray(const std::string& path) {
  return FromMat<std::uint8_t>(ReadMat(path, PixelRequest::kGray8));
}

ImageU16 ReadImageU16(const std::string& path) {
  cv::Mat mat = ReadMat(path, PixelRequest::kGrayAnyDepth);
  CheckInput(mat.channels() == 1, "{}: expected a single-channel image", path);
  if (mat.depth() != CV_16U) mat.convertTo(mat, CV_16U);
  return FromMat<std::uint16_t>(mat);
}

void WriteImage(const std::string& path, const ImageU8& image) { WriteMat(path, image); }
void WriteImage(const std::string& path, const ImageU16& image) { WriteMat(path, image); }

ImageU8 LinearToSrgb8(const ImageF& linear) {
  ImageU8 out(linear.width(), linear.height(), linear.channels());
  for (int y = 0; y < linear.height(); ++y) {
    const float* src = linear.row(y);
    std::uint8_t* dst = out.row(y);
    for (int i = 0; i < linear.width() * linear.channels(); ++i) dst[i] = LinearToSrgb8(src[i]);
  }
  return out;
}

ImageF Srgb8ToLinear(const ImageU8& srgb) {
  std::array<float, 256> table;
  for (int v = 0; v < 256; ++v) table[v] = SrgbToLinear(v / 255.f);
  ImageF out(srgb.width(), srgb.height(), srgb.channels());
  for (int y = 0; y < srgb.height(); ++y) {
    const std::uint8_t* src = srgb.row(y);
    float* dst = out.row(y);
    for (int i = 0; i < srgb.width() * srgb.channels(); ++i) dst[i] = table[src[i]];
  }
  return out;
}

}  // namespace rayset

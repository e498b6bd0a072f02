#include "rayset/core/io/image_io.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "rayset/core/io/atomic_file.h"
#include "rayset/core/io/image_integrity.h"

namespace rayset {
namespace {

cv::Mat ReadMat(const std::string& path, int flags) {
  CheckInput(std::filesystem::is_regular_file(path), "{}: no such file", path);
  std::error_code error;
  std::vector<std::uint8_t> bytes(std::filesystem::file_size(path, error));
  std::ifstream file(path, std::ios::binary);
  file.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size()));
  CheckInput(!error && file.gcount() == std::streamsize(bytes.size()), "{}: cannot read", path);
  // Checked here, so that the codec is handed only whole files of a bounded size.
  CheckImageFile(bytes, path);
  cv::Mat mat;
  try {
    mat = cv::imdecode(bytes, flags);
  } catch (const cv::Exception& e) {
    throw InputError(path + ": not a readable image (" + e.err + ")");
  }
  CheckInput(!mat.empty(), "{}: not a readable image", path);
  return mat;
}

template <typename T>
void WriteMat(const std::string& path, const Image<T>& image) {
  CheckInput(image.channels() == 1 || image.channels() == 3,
             "{}: images are written with 1 or 3 channels, not {}", path, image.channels());
  CheckInput(!image.empty(), "{}: cannot write an empty image", path);
  // ToMat shares the caller's pixels: convert into a new buffer, never in place.
  cv::Mat mat = ToMat(image);
  if (image.channels() == 3) {
    cv::Mat bgr;
    cv::cvtColor(mat, bgr, cv::COLOR_RGB2BGR);
    mat = bgr;
  }
  AtomicFile output(path);
  bool written = false;
  try {
    written = cv::imwrite(output.temp_path(), mat);
  } catch (const cv::Exception& e) {
    throw InputError(path + ": " + e.err);
  }
  CheckInput(written, "{}: cannot write image", path);
  output.Commit();
}

float SrgbToLinear(float v) {
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

float LinearToSrgb(float v) {
  v = std::clamp(v, 0.f, 1.f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;
}

}  // namespace

ImageU8 ReadImageRgb(const std::string& path) {
  cv::Mat bgr = ReadMat(path, cv::IMREAD_COLOR);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return FromMat<std::uint8_t>(rgb);
}

ImageU8 ReadImageGray(const std::string& path) {
  return FromMat<std::uint8_t>(ReadMat(path, cv::IMREAD_GRAYSCALE));
}

ImageU16 ReadImageU16(const std::string& path) {
  cv::Mat mat = ReadMat(path, cv::IMREAD_ANYDEPTH);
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
    for (int i = 0; i < linear.width() * linear.channels(); ++i)
      dst[i] = std::uint8_t(std::lround(255.f * LinearToSrgb(src[i])));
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

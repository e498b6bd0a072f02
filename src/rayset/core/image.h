#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>

#include <opencv2/core/mat.hpp>

#include "rayset/core/error.h"

namespace rayset {

// A 2D array of pixels with `channels` interleaved values of T each. Rows may be padded
// (row_stride() >= width * channels, in elements) and several images may share one buffer:
// copies and View() are shallow, Clone() is deep. This is cv::Mat's model, so FromMat and
// ToMat convert without copying.
template <typename T>
class Image {
 public:
  Image() = default;
  Image(int width, int height, int channels, T fill = T{}) {
    Allocate(width, height, channels);
    std::fill(data_, data_ + std::size_t(width) * height * channels, fill);
  }
  // An image whose every pixel the caller writes next, left unwritten until then: filling it
  // first would cost a pass over memory, and in one thread the first touch of every page too
  // (the page faults of a fresh buffer), where rows written in parallel share them out.
  static Image Uninitialized(int width, int height, int channels) {
    Image image;
    image.Allocate(width, height, channels);
    return image;
  }
  // Wraps memory that `owner` keeps alive.
  Image(T* data, int width, int height, int channels, std::ptrdiff_t row_stride,
        std::shared_ptr<void> owner)
      : data_(data),
        owner_(std::move(owner)),
        width_(width),
        height_(height),
        channels_(channels),
        row_stride_(row_stride) {}

  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return channels_; }
  std::ptrdiff_t row_stride() const { return row_stride_; }
  bool empty() const { return width_ == 0 || height_ == 0; }
  bool contiguous() const { return row_stride_ == std::ptrdiff_t{width_} * channels_; }

  T* row(int y) { return data_ + y * row_stride_; }
  const T* row(int y) const { return data_ + y * row_stride_; }
  T* pixel(int x, int y) { return row(y) + std::ptrdiff_t{x} * channels_; }
  const T* pixel(int x, int y) const { return row(y) + std::ptrdiff_t{x} * channels_; }
  T& at(int x, int y, int c = 0) { return pixel(x, y)[c]; }
  const T& at(int x, int y, int c = 0) const { return pixel(x, y)[c]; }
  bool Contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

  void Fill(T value) {
    for (int y = 0; y < height_; ++y) std::fill(row(y), row(y) + width_ * channels_, value);
  }

  Image Clone() const {
    Image copy(width_, height_, channels_);
    for (int y = 0; y < height_; ++y) std::copy(row(y), row(y) + width_ * channels_, copy.row(y));
    return copy;
  }

  // The sub-rectangle [x, x + w) × [y, y + h), sharing this image's memory.
  Image View(int x, int y, int w, int h) const {
    CheckInput(x >= 0 && y >= 0 && w >= 0 && h >= 0 && x + w <= width_ && y + h <= height_,
               "view {}x{}+{}+{} lies outside a {}x{} image", w, h, x, y, width_, height_);
    return Image(const_cast<T*>(pixel(x, y)), w, h, channels_, row_stride_, owner_);
  }

  // Bilinear interpolation at continuous pixel coordinates, where pixel (i, j) covers
  // [i, i+1) × [j, j+1) and its centre is (i + 0.5, j + 0.5). Outside the centres the border
  // pixels are extended. Writes channels() values to `out`.
  void SampleBilinear(double x, double y, float* out) const {
    const double fx = std::clamp(x - 0.5, 0.0, double(width_ - 1));
    const double fy = std::clamp(y - 0.5, 0.0, double(height_ - 1));
    const int x0 = std::min(int(fx), width_ - 1), y0 = std::min(int(fy), height_ - 1);
    const int x1 = std::min(x0 + 1, width_ - 1), y1 = std::min(y0 + 1, height_ - 1);
    const float ax = float(fx - x0), ay = float(fy - y0);
    const T *p00 = pixel(x0, y0), *p10 = pixel(x1, y0), *p01 = pixel(x0, y1), *p11 = pixel(x1, y1);
    auto blend = [&](int c) {
      const float top = float(p00[c]) + ax * (float(p10[c]) - float(p00[c]));
      const float bottom = float(p01[c]) + ax * (float(p11[c]) - float(p01[c]));
      out[c] = top + ay * (bottom - top);
    };
    // RGB with a fixed count, unrolled: the camera-field renderers sample millions per frame.
    if (channels_ == 3) {
      blend(0);
      blend(1);
      blend(2);
      return;
    }
    for (int c = 0; c < channels_; ++c) blend(c);
  }

 private:
  void Allocate(int width, int height, int channels) {
    CheckInput(width >= 0 && height >= 0 && channels > 0,
               "image size {}x{} with {} channels is invalid", width, height, channels);
    const std::size_t count = std::size_t(width) * height * channels;
    std::shared_ptr<T[]> buffer(new T[count]);
    data_ = buffer.get();
    owner_ = std::move(buffer);
    width_ = width;
    height_ = height;
    channels_ = channels;
    row_stride_ = std::ptrdiff_t{width} * channels;
  }

  T* data_ = nullptr;
  std::shared_ptr<void> owner_;
  int width_ = 0;
  int height_ = 0;
  int channels_ = 1;
  std::ptrdiff_t row_stride_ = 0;
};

using ImageU8 = Image<std::uint8_t>;
using ImageU16 = Image<std::uint16_t>;
using ImageF = Image<float>;

// Zero-copy views between Image<T> and cv::Mat. The Mat's depth must match T (CV_8U for
// uint8_t, CV_16U, CV_32S, CV_32F, CV_64F); the result shares memory with the argument and
// keeps it alive.
template <typename T>
Image<T> FromMat(const cv::Mat& mat) {
  CheckInput(mat.depth() == cv::DataType<T>::depth, "cv::Mat of depth {} cannot be viewed as {}",
             mat.depth(), cv::DataType<T>::depth);
  CheckInput(mat.dims == 2 && mat.step[0] % sizeof(T) == 0, "cv::Mat is not a 2D strided image");
  auto keep_alive = std::make_shared<cv::Mat>(mat);
  return Image<T>(reinterpret_cast<T*>(keep_alive->data), mat.cols, mat.rows, mat.channels(),
                  std::ptrdiff_t(mat.step[0] / sizeof(T)), keep_alive);
}

// A cv::Mat header over the image's pixels; valid while the image's buffer lives.
template <typename T>
cv::Mat ToMat(const Image<T>& image) {
  return cv::Mat(image.height(), image.width(),
                 CV_MAKETYPE(cv::DataType<T>::depth, image.channels()),
                 const_cast<T*>(image.row(0)), std::size_t(image.row_stride()) * sizeof(T));
}

}  // namespace rayset

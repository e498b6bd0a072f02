#include "rayset/spiral/spiral_compress.h"

#include <algorithm>
#include <cmath>

#include <opencv2/core.hpp>

#include "rayset/core/error.h"

namespace rayset::spiral {
namespace {

constexpr int kCodewords = 256;

// Vectors of `dimension` bytes: one per pixel (3) or per 2 × 2 block (12, pixels in row order,
// the last row and column repeated on odd sizes).
std::vector<std::uint8_t> Vectors(const ImageU8& image, int dimension) {
  std::vector<std::uint8_t> out;
  if (dimension == 3) {
    for (int y = 0; y < image.height(); ++y)
      out.insert(out.end(), image.row(y), image.row(y) + 3 * image.width());
    return out;
  }
  for (int by = 0; by < (image.height() + 1) / 2; ++by) {
    for (int bx = 0; bx < (image.width() + 1) / 2; ++bx) {
      for (int dy = 0; dy < 2; ++dy) {
        for (int dx = 0; dx < 2; ++dx) {
          const std::uint8_t* p = image.pixel(std::min(2 * bx + dx, image.width() - 1),
                                              std::min(2 * by + dy, image.height() - 1));
          out.insert(out.end(), p, p + 3);
        }
      }
    }
  }
  return out;
}

VdCode Encode(const std::vector<ImageU8>& images, const CompressionOptions& options,
              VdEncoding encoding, int dimension) {
  options.Check();
  std::vector<std::vector<std::uint8_t>> vectors;
  std::int64_t total = 0;
  for (const ImageU8& image : images) {
    vectors.push_back(Vectors(image, dimension));
    total += std::int64_t(vectors.back().size()) / dimension;
  }
  CheckInput(total > 0, "no view-dependent pixels to compress");
  // Training set: every stride-th vector.
  const std::int64_t stride = std::max<std::int64_t>(1, total / options.max_training_vectors);
  cv::Mat training(int((total + stride - 1) / stride), dimension, CV_32F);
  std::int64_t index = 0;
  int row = 0;
  for (const std::vector<std::uint8_t>& image : vectors) {
    for (std::size_t v = 0; v < image.size() / dimension; ++v, ++index) {
      if (index % stride != 0 || row >= training.rows) continue;
      for (int c = 0; c < dimension; ++c) training.at<float>(row, c) = image[v * dimension + c];
      ++row;
    }
  }
  training = training.rowRange(0, row);
  const int clusters = std::min(kCodewords, training.rows);
  cv::Mat labels, centers;
  cv::theRNG().state = 0x5e11a1;
  cv::kmeans(
      training, clusters, labels,
      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, options.iterations, 0.5),
      options.attempts, cv::KMEANS_PP_CENTERS, centers);
  VdCode code;
  code.encoding = encoding;
  code.codebook.assign(std::size_t(kCodewords) * dimension, 0);
  for (int i = 0; i < clusters; ++i) {
    for (int c = 0; c < dimension; ++c) {
      code.codebook[i * dimension + c] =
          std::uint8_t(std::clamp(std::lround(centers.at<float>(i, c)), 0L, 255L));
    }
  }
  // Every vector to its nearest codeword (in bytes, as decoded).
  for (const std::vector<std::uint8_t>& image : vectors) {
    std::vector<std::uint8_t>& indices = code.data.emplace_back(image.size() / dimension);
    for (std::size_t v = 0; v < indices.size(); ++v) {
      int best = 0, best_distance = 1 << 30;
      for (int i = 0; i < clusters; ++i) {
        int distance = 0;
        for (int c = 0; c < dimension; ++c) {
          const int d = int(image[v * dimension + c]) - code.codebook[i * dimension + c];
          distance += d * d;
        }
        if (distance < best_distance) {
          best_distance = distance;
          best = i;
        }
      }
      indices[v] = std::uint8_t(best);
    }
  }
  return code;
}

}  // namespace

void CompressionOptions::Check() const {
  CheckInput(max_training_vectors > 0 && iterations > 0 && attempts > 0,
             "compression: training vectors {}, iterations {} and attempts {} must be positive",
             max_training_vectors, iterations, attempts);
}

VdCode EncodePalette(const std::vector<ImageU8>& images, const CompressionOptions& options) {
  return Encode(images, options, VdEncoding::kPalette, 3);
}

VdCode EncodeVq(const std::vector<ImageU8>& images, const CompressionOptions& options) {
  return Encode(images, options, VdEncoding::kVq, 12);
}

std::vector<ImageU8> Decode(const VdCode& code, const std::vector<int>& widths,
                            const std::vector<int>& heights) {
  CheckInput(code.data.size() == widths.size() && widths.size() == heights.size(),
             "view-dependent code holds {} images, not {}", code.data.size(), widths.size());
  const int dimension = code.encoding == VdEncoding::kVq ? 12 : 3;
  CheckInput(code.encoding == VdEncoding::kRaw ||
                 code.codebook.size() == std::size_t(kCodewords) * dimension,
             "view-dependent codebook has {} bytes, not {}", code.codebook.size(),
             kCodewords * dimension);
  std::vector<ImageU8> images;
  for (std::size_t i = 0; i < widths.size(); ++i) {
    const int w = widths[i], h = heights[i];
    const std::vector<std::uint8_t>& data = code.data[i];
    ImageU8& image = images.emplace_back(w, h, 3);
    const std::size_t expected = code.encoding == VdEncoding::kRaw ? std::size_t(w) * h * 3
                                 : code.encoding == VdEncoding::kPalette
                                     ? std::size_t(w) * h
                                     : std::size_t((w + 1) / 2) * ((h + 1) / 2);
    CheckInput(data.size() == expected, "view-dependent image {} holds {} bytes, not {}", i,
               data.size(), expected);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const std::uint8_t* source = nullptr;
        switch (code.encoding) {
          case VdEncoding::kRaw:
            source = &data[(std::size_t(y) * w + x) * 3];
            break;
          case VdEncoding::kPalette:
            source = &code.codebook[data[std::size_t(y) * w + x] * 3];
            break;
          case VdEncoding::kVq: {
            const std::uint8_t block = data[std::size_t(y / 2) * ((w + 1) / 2) + x / 2];
            source = &code.codebook[block * 12 + ((y % 2) * 2 + x % 2) * 3];
            break;
          }
        }
        std::copy(source, source + 3, image.pixel(x, y));
      }
    }
  }
  return images;
}

}  // namespace rayset::spiral

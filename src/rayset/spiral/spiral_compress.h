#pragma once

#include <vector>

#include "rayset/core/image.h"
#include "rayset/spiral/spiral_object.h"

namespace rayset::spiral {

// Compression of the view-dependent images of one texture (4.2.6). The codebooks are found by
// k-means (OpenCV's cv::kmeans, k-means++ seeding, fixed seed: deterministic) over all pixels or
// blocks of the texture's images.
struct CompressionOptions {
  // Pixels (or 2 × 2 blocks) drawn evenly from the images to train the codebook; all of them
  // when there are fewer.
  int max_training_vectors = 60000;
  // k-means iterations and restarts.
  int iterations = 20;
  int attempts = 1;
  // Throws InputError for non-positive values.
  void Check() const;
};

// A 256-colour palette: one byte per pixel.
VdCode EncodePalette(const std::vector<ImageU8>& images, const CompressionOptions& options);
// 12-dimensional vector quantisation: 256 codewords of 2 × 2 RGB pixels, one byte per block.
VdCode EncodeVq(const std::vector<ImageU8>& images, const CompressionOptions& options);

// The images back from any code; `widths` and `heights` give each image's size. Throws
// InputError when the code does not match the sizes.
std::vector<ImageU8> Decode(const VdCode& code, const std::vector<int>& widths,
                            const std::vector<int>& heights);

}  // namespace rayset::spiral

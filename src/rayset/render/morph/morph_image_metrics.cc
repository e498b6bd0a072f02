#include "rayset/render/morph/morph_image_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rayset {

double MaskedPsnrDb(const ImageU8& a, const ImageU8& b, const ImageU8* mask) {
  CheckInput(a.width() == b.width() && a.height() == b.height() && a.channels() == b.channels(),
             "PSNR of images of different sizes");
  double sum = 0;
  std::size_t count = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) {
      if (mask != nullptr && mask->at(x, y) == 0) continue;
      for (int c = 0; c < a.channels(); ++c) {
        const double d = double(a.at(x, y, c)) - b.at(x, y, c);
        sum += d * d;
        ++count;
      }
    }
  }
  CheckInput(count > 0, "PSNR over an empty mask");
  if (sum == 0) return std::numeric_limits<double>::infinity();
  return 10 * std::log10(255.0 * 255.0 / (sum / count));
}

ImageU8 AbsoluteDifference(const ImageU8& a, const ImageU8& b, double gain) {
  CheckInput(a.width() == b.width() && a.height() == b.height() && a.channels() == b.channels(),
             "difference of images of different sizes");
  ImageU8 out(a.width(), a.height(), a.channels());
  for (int y = 0; y < a.height(); ++y)
    for (int i = 0; i < a.width() * a.channels(); ++i)
      out.row(y)[i] = std::uint8_t(
          std::min(255.0, std::round(gain * std::abs(double(a.row(y)[i]) - double(b.row(y)[i])))));
  return out;
}

}  // namespace rayset

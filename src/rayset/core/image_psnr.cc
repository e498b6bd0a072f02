#include "rayset/core/image_psnr.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "rayset/core/error.h"

namespace rayset {

double ImagePsnrDb(const ImageU8& a, const ImageU8& b, const ImageU8* mask) {
  CheckInput(a.width() == b.width() && a.height() == b.height() && a.channels() == b.channels(),
             "images to compare differ: {}x{}x{} and {}x{}x{}", a.width(), a.height(), a.channels(),
             b.width(), b.height(), b.channels());
  if (mask != nullptr)
    CheckInput(mask->width() == a.width() && mask->height() == a.height() && mask->channels() == 1,
               "PSNR mask is {}x{}x{}, the images {}x{}", mask->width(), mask->height(),
               mask->channels(), a.width(), a.height());
  double sum = 0;
  std::int64_t pixels = 0;
  for (int y = 0; y < a.height(); ++y) {
    const std::uint8_t *pa = a.row(y), *pb = b.row(y);
    const std::uint8_t* pm = mask != nullptr ? mask->row(y) : nullptr;
    for (int x = 0; x < a.width(); ++x) {
      if (pm != nullptr && pm[x] == 0) continue;
      ++pixels;
      for (int c = 0; c < a.channels(); ++c) {
        const double d = double(pa[x * a.channels() + c]) - pb[x * a.channels() + c];
        sum += d * d;
      }
    }
  }
  if (pixels == 0) return std::numeric_limits<double>::quiet_NaN();
  const double mse = sum / (double(pixels) * a.channels());
  return mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
}

}  // namespace rayset

#include "rayset/morph/morph_image_metrics.h"

#include <algorithm>
#include <cmath>

namespace rayset::morph {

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

}  // namespace rayset::morph

#include "rayset/morph/cross_dissolve.h"

#include <cmath>

namespace rayset::morph {

void CheckMorphT(double t) { CheckInput(t >= 0 && t <= 1, "t = {} lies outside [0, 1]", t); }

ImageU8 CrossDissolve(const ImageU8& a, const ImageU8& b, double t) {
  CheckMorphT(t);
  CheckInput(a.width() == b.width() && a.height() == b.height() && a.channels() == b.channels(),
             "images differ in size: {}x{}x{} and {}x{}x{}", a.width(), a.height(), a.channels(),
             b.width(), b.height(), b.channels());
  ImageU8 out(a.width(), a.height(), a.channels());
  for (int y = 0; y < a.height(); ++y)
    for (int i = 0; i < a.width() * a.channels(); ++i)
      out.row(y)[i] = std::uint8_t(std::lround((1 - t) * a.row(y)[i] + t * b.row(y)[i]));
  return out;
}

}  // namespace rayset::morph

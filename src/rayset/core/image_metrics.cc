#include "rayset/core/image_metrics.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "rayset/core/error.h"

namespace rayset {
namespace {

void CheckSame(const ImageU8& a, const ImageU8& b) {
  CheckInput(a.width() == b.width() && a.height() == b.height() && a.channels() == b.channels(),
             "images to compare differ: {}x{}x{} and {}x{}x{}", a.width(), a.height(), a.channels(),
             b.width(), b.height(), b.channels());
}

}  // namespace

double ImagePsnrDb(const ImageU8& a, const ImageU8& b, const ImageU8* mask) {
  CheckSame(a, b);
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

double ImageSsim(const ImageU8& a, const ImageU8& b) {
  CheckSame(a, b);
  const double c1 = std::pow(0.01 * 255, 2), c2 = std::pow(0.03 * 255, 2);
  auto blur = [](const cv::Mat& m) {
    cv::Mat out;
    cv::GaussianBlur(m, out, cv::Size(11, 11), 1.5, 1.5, cv::BORDER_REFLECT);
    return out;
  };
  std::vector<cv::Mat> xs, ys;
  cv::split(ToMat(a), xs);
  cv::split(ToMat(b), ys);
  double sum = 0;
  // One channel at a time: OpenCV's matrix expressions add scalars to the first channel only.
  for (int c = 0; c < a.channels(); ++c) {
    cv::Mat x, y;
    xs[c].convertTo(x, CV_64F);
    ys[c].convertTo(y, CV_64F);
    const cv::Mat mx = blur(x), my = blur(y);
    const cv::Mat sxx = blur(x.mul(x)) - mx.mul(mx), syy = blur(y.mul(y)) - my.mul(my),
                  sxy = blur(x.mul(y)) - mx.mul(my);
    const cv::Mat numerator = (2 * mx.mul(my) + c1).mul(2 * sxy + c2);
    const cv::Mat denominator = (mx.mul(mx) + my.mul(my) + c1).mul(sxx + syy + c2);
    cv::Mat map;
    cv::divide(numerator, denominator, map);
    sum += cv::mean(map)[0];
  }
  return sum / a.channels();
}

}  // namespace rayset

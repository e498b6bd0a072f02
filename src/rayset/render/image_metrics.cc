#include "rayset/render/image_metrics.h"

#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "rayset/core/error.h"

namespace rayset::render {

namespace {

void CheckSame(const ImageU8& a, const ImageU8& b) {
  CheckInput(a.width() == b.width() && a.height() == b.height() && a.channels() == b.channels(),
             "images to compare differ: {}x{}x{} and {}x{}x{}", a.width(), a.height(), a.channels(),
             b.width(), b.height(), b.channels());
}

}  // namespace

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

}  // namespace rayset::render

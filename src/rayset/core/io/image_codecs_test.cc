#include "rayset/core/io/image_codecs.h"

#include <functional>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "rayset/core/error.h"
#include "rayset/core/input_error_message.h"

namespace rayset {
namespace {

// OpenCV's imgcodecs is the reference: the decoders here must give what cv::imdecode gives.

// A picture with edges, gradients and every value of each channel (RGB order), `type` CV_8UC3
// or CV_16UC3.
cv::Mat TestPicture(int type = CV_8UC3) {
  cv::Mat rgb(37, 53, CV_8UC3);
  for (int y = 0; y < rgb.rows; ++y)
    for (int x = 0; x < rgb.cols; ++x)
      rgb.at<cv::Vec3b>(y, x) = cv::Vec3b(std::uint8_t(5 * x), std::uint8_t(7 * y),
                                          std::uint8_t((x * y + (x > 20 ? 128 : 0)) % 256));
  if (type == CV_8UC3) return rgb;
  cv::Mat wide;
  rgb.convertTo(wide, CV_16UC3, 257);
  wide += cv::Scalar(3, 100, 201);  // low bytes that differ from the high ones
  return wide;
}

std::string ToString(const std::vector<uchar>& bytes) {
  return std::string(bytes.begin(), bytes.end());
}

// `image` in RGB order encoded by OpenCV (which expects BGR).
std::string OpenCvEncoded(const cv::Mat& rgb_or_gray, const std::string& extension) {
  cv::Mat bgr = rgb_or_gray;
  if (rgb_or_gray.channels() == 3) cv::cvtColor(rgb_or_gray, bgr, cv::COLOR_RGB2BGR);
  std::vector<uchar> bytes;
  EXPECT_TRUE(cv::imencode(extension, bgr, bytes));
  return ToString(bytes);
}

cv::Mat OpenCvDecoded(const std::string& bytes, int flags) {
  cv::Mat mat = cv::imdecode(std::vector<uchar>(bytes.begin(), bytes.end()), flags);
  if (mat.channels() == 3) cv::cvtColor(mat, mat, cv::COLOR_BGR2RGB);
  return mat;
}

void ExpectSame(const cv::Mat& a, const cv::Mat& b) {
  ASSERT_EQ(a.type(), b.type());
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0);
}

struct Request {
  PixelRequest request;
  int imread_flags;
};
const Request kRequests[] = {{PixelRequest::kRgb8, cv::IMREAD_COLOR},
                             {PixelRequest::kGray8, cv::IMREAD_GRAYSCALE},
                             {PixelRequest::kGrayAnyDepth, cv::IMREAD_ANYDEPTH}};

TEST(ImageCodecsTest, PngDecodesAsOpenCvDoes) {
  cv::Mat gray8, gray16, rgba;
  cv::cvtColor(TestPicture(), gray8, cv::COLOR_RGB2GRAY);
  cv::cvtColor(TestPicture(CV_16UC3), gray16, cv::COLOR_RGB2GRAY);
  cv::cvtColor(TestPicture(), rgba, cv::COLOR_RGB2RGBA);
  rgba.col(3).setTo(cv::Scalar(9, 9, 9, 17));
  for (const cv::Mat& source : {TestPicture(), TestPicture(CV_16UC3), gray8, gray16, rgba}) {
    const std::string png = OpenCvEncoded(source, ".png");
    for (const Request& r : kRequests) {
      SCOPED_TRACE(testing::Message() << "type " << source.type() << ", flags " << r.imread_flags);
      ExpectSame(DecodePng(png, r.request), OpenCvDecoded(png, r.imread_flags));
    }
  }
}

TEST(ImageCodecsTest, PngEncodingIsLossless) {
  cv::Mat gray16;
  cv::cvtColor(TestPicture(CV_16UC3), gray16, cv::COLOR_RGB2GRAY);
  for (const cv::Mat& source : {TestPicture(), TestPicture(CV_16UC3), gray16}) {
    const cv::Mat back = OpenCvDecoded(EncodePng(source), cv::IMREAD_UNCHANGED);
    ExpectSame(back, source);
  }
}

TEST(ImageCodecsTest, JpegDecodesAsOpenCvDoes) {
  cv::Mat gray;
  cv::cvtColor(TestPicture(), gray, cv::COLOR_RGB2GRAY);
  for (const cv::Mat& source : {TestPicture(), gray}) {
    const std::string jpeg = OpenCvEncoded(source, ".jpg");
    for (const Request& r : kRequests) {
      SCOPED_TRACE(testing::Message()
                   << "channels " << source.channels() << ", flags " << r.imread_flags);
      ExpectSame(DecodeJpeg(jpeg, r.request), OpenCvDecoded(jpeg, r.imread_flags));
    }
  }
}

TEST(ImageCodecsTest, JpegEncodesAtOpenCvsDefaultQuality) {
  const cv::Mat source = TestPicture();
  const cv::Mat ours = OpenCvDecoded(EncodeJpeg(source), cv::IMREAD_COLOR);
  const cv::Mat opencv = OpenCvDecoded(OpenCvEncoded(source, ".jpg"), cv::IMREAD_COLOR);
  EXPECT_NEAR(cv::PSNR(ours, source), cv::PSNR(opencv, source), 0.05);
  // A smooth picture keeps its detail at that quality.
  cv::Mat smooth;
  cv::GaussianBlur(source, smooth, cv::Size(0, 0), 3);
  EXPECT_GT(cv::PSNR(OpenCvDecoded(EncodeJpeg(smooth), cv::IMREAD_COLOR), smooth), 40.0);
}

TEST(ImageCodecsTest, TruncatedAndCorruptFilesAreRefused) {
  const std::string png = EncodePng(TestPicture());
  const std::string jpeg = EncodeJpeg(TestPicture());
  EXPECT_EQ(
      InputErrorMessage([&] { DecodePng(png.substr(0, png.size() / 2), PixelRequest::kRgb8); }),
      "not a readable PNG (the file ends early)");
  EXPECT_EQ(InputErrorMessage([&] { DecodePng("GIF89a", PixelRequest::kRgb8); }),
            "not a PNG (no PNG signature)");
  std::string bad_crc = png;
  bad_crc[50] ^= 0x55;  // inside the first IDAT chunk's data
  EXPECT_NE(InputErrorMessage([&] {
              DecodePng(bad_crc, PixelRequest::kRgb8);
            }).find("not a readable PNG"),
            std::string::npos);
  EXPECT_EQ(
      InputErrorMessage([&] { DecodeJpeg(jpeg.substr(0, jpeg.size() / 2), PixelRequest::kRgb8); }),
      "not a readable JPEG (Premature end of JPEG file)");
  EXPECT_NE(InputErrorMessage([&] {
              DecodeJpeg(jpeg.substr(0, 100), PixelRequest::kGray8);
            }).find("not a readable JPEG"),
            std::string::npos);
}

TEST(ImageCodecsTest, EncodersRefuseOtherTypes) {
  EXPECT_EQ(InputErrorMessage([] { EncodePng(cv::Mat(2, 2, CV_32FC1)); }),
            "PNGs are encoded from non-empty 8- or 16-bit images with 1 or 3 channels");
  EXPECT_EQ(InputErrorMessage([] { EncodeJpeg(cv::Mat(2, 2, CV_16UC3)); }),
            "JPEGs are encoded from non-empty 8-bit images with 1 or 3 channels");
}

}  // namespace
}  // namespace rayset

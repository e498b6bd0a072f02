#include "rayset/core/io/image_integrity.h"

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "rayset/core/error.h"

namespace rayset {
namespace {

using Bytes = std::vector<std::uint8_t>;

// A 40 x 30 colour gradient encoded by OpenCV (an independent encoder of whole files).
Bytes Encode(const std::string& extension, const std::vector<int>& params = {}) {
  cv::Mat image(30, 40, CV_8UC3);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) image.at<cv::Vec3b>(y, x) = cv::Vec3b(x * 6, y * 8, 77);
  Bytes bytes;
  EXPECT_TRUE(cv::imencode(extension, image, bytes, params));
  return bytes;
}

// The message of the InputError that CheckImageFile throws, or "" when it accepts the bytes.
std::string Verdict(const Bytes& bytes) {
  try {
    CheckImageFile(bytes, "x");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ImageIntegrityTest, AcceptsWholePngAndJpegFiles) {
  EXPECT_EQ(Verdict(Encode(".png")), "");
  EXPECT_EQ(Verdict(Encode(".jpg")), "");
  EXPECT_EQ(Verdict(Encode(".jpg", {cv::IMWRITE_JPEG_PROGRESSIVE, 1})), "");
  // Restart markers inside the scan data (FF D0..D7) do not end it.
  EXPECT_EQ(Verdict(Encode(".jpg", {cv::IMWRITE_JPEG_RST_INTERVAL, 1})), "");
  // Data after EOI (cameras append thumbnails and videos there) is not the image's business.
  Bytes trailing = Encode(".jpg");
  trailing.insert(trailing.end(), {1, 2, 3});
  EXPECT_EQ(Verdict(trailing), "");
  // Formats other than PNG and JPEG are the codec's to judge.
  EXPECT_EQ(Verdict(Encode(".bmp")), "");
}

TEST(ImageIntegrityTest, RejectsEveryTruncationOfAPngAndAJpeg) {
  for (const std::string extension : {".png", ".jpg"}) {
    const Bytes whole = Encode(extension);
    const std::string needle = extension == ".png" ? "truncated PNG" : "truncated JPEG";
    // Every cut after the signature, the 2 bytes before EOI (FF D9) included.
    for (std::size_t size = 8; size < whole.size(); ++size) {
      const std::string verdict = Verdict(Bytes(whole.begin(), whole.begin() + size));
      ASSERT_NE(verdict.find(needle), std::string::npos)
          << extension << " cut to " << size << " of " << whole.size() << " bytes: " << verdict;
    }
  }
}

TEST(ImageIntegrityTest, RejectsACorruptPngChunk) {
  Bytes png = Encode(".png");
  png[png.size() / 2] ^= 0x40;  // inside IDAT
  EXPECT_NE(Verdict(png).find("chunk 'IDAT' fails its CRC"), std::string::npos) << Verdict(png);
}

// A file that announces a huge image is refused before any decoder allocates for it.
TEST(ImageIntegrityTest, RejectsSizesBeyondTheLimit) {
  cv::Mat wide(1, 70000, CV_8UC1, cv::Scalar(9));
  Bytes png;
  ASSERT_TRUE(cv::imencode(".png", wide, png));
  EXPECT_NE(Verdict(png).find("size 70000x1 exceeds the limit of 65536 px a side"),
            std::string::npos)
      << Verdict(png);

  Bytes jpeg = Encode(".jpg");
  // SOF0's height and width: the first FF C0 segment, then length (2), precision (1).
  for (std::size_t i = 2; i + 8 < jpeg.size(); ++i)
    if (jpeg[i] == 0xFF && jpeg[i + 1] == 0xC0) {
      jpeg[i + 5] = jpeg[i + 6] = 0xFF;  // height 65535
      jpeg[i + 7] = jpeg[i + 8] = 0xFF;  // width 65535
      break;
    }
  EXPECT_NE(Verdict(jpeg).find("exceeds the limit of 268435456 pixels"), std::string::npos)
      << Verdict(jpeg);
}

}  // namespace
}  // namespace rayset

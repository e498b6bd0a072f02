#include "rayset/core/io/pfm.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

namespace rayset {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("rayset_pfm_test_" + name)).string();
}

TEST(PfmTest, RoundTripKeepsValuesAndInfinity) {
  ImageF image(5, 3, 1);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) image.at(x, y) = float(10 * y + x);
  image.at(2, 1) = std::numeric_limits<float>::infinity();
  const std::string path = TempPath("roundtrip.pfm");
  WritePfm(path, image);
  const ImageF back = ReadPfm(path);
  ASSERT_EQ(back.width(), 5);
  ASSERT_EQ(back.height(), 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) EXPECT_EQ(back.at(x, y), image.at(x, y));
  EXPECT_TRUE(std::isinf(back.at(2, 1)));
}

TEST(PfmTest, StoresRowsBottomToTop) {
  // A hand-written 1x2 big-endian file: the first stored row is the bottom one.
  const std::string path = TempPath("bottom_up.pfm");
  {
    std::ofstream file(path, std::ios::binary);
    file << "Pf\n1 2\n1.0\n";
    const unsigned char bottom[4] = {0x40, 0x00, 0x00, 0x00};  // 2.0f big-endian
    const unsigned char top[4] = {0x3f, 0x80, 0x00, 0x00};     // 1.0f big-endian
    file.write(reinterpret_cast<const char*>(bottom), 4);
    file.write(reinterpret_cast<const char*>(top), 4);
  }
  const ImageF image = ReadPfm(path);
  EXPECT_EQ(image.at(0, 0), 1.f);
  EXPECT_EQ(image.at(0, 1), 2.f);
}

TEST(PfmTest, RejectsMissingTruncatedAndForeignFiles) {
  EXPECT_THROW(ReadPfm(TempPath("does_not_exist.pfm")), InputError);
  const std::string truncated = TempPath("truncated.pfm");
  {
    std::ofstream file(truncated, std::ios::binary);
    file << "PF\n4 4\n-1\n" << std::string(10, '\0');
  }
  EXPECT_THROW(ReadPfm(truncated), InputError);
  const std::string foreign = TempPath("foreign.pfm");
  {
    std::ofstream file(foreign, std::ios::binary);
    file << "P6\n4 4\n255\n";
  }
  EXPECT_THROW(ReadPfm(foreign), InputError);
}

// The header's size is checked against the limits and the file's length before anything is
// allocated: a 65536 x 65536 header is refused by the pixel limit, a smaller one that the file
// does not fill by the length.
TEST(PfmTest, RejectsHeadersAnnouncingMoreThanTheFileOrTheLimit) {
  const auto expect_error = [](const std::string& header, const std::string& needle) {
    const std::string path = TempPath("announces.pfm");
    {
      std::ofstream file(path, std::ios::binary);
      file << header << std::string(64, '\0');
    }
    try {
      ReadPfm(path);
      ADD_FAILURE() << header << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error("Pf\n65536 65536\n-1\n", "exceeds the limit of 268435456 pixels");
  expect_error("PF\n70000 1\n-1\n", "exceeds the limit of 65536 px a side");
  expect_error("Pf\n4096 4096\n-1\n", "need 67108864 bytes, the file holds 64");
  expect_error("Pf\n99999999999999999999 1\n-1\n", "not a PFM file");
  expect_error("Pf\n-4 4\n-1\n", "must be positive");
  expect_error("Pf\n4 4\n0\n", "bad PFM scale 0");
}

}  // namespace
}  // namespace rayset

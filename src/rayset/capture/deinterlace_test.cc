#include "rayset/capture/deinterlace.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "rayset/capture/picture_sequence.h"
#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"

namespace rayset::capture {
namespace {
namespace fs = std::filesystem;

// A frame whose value rises linearly with y: row y (centre y + 0.5) holds 10 · (y + 0.5).
ImageU8 Ramp(int w, int h) {
  ImageU8 frame(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) frame.at(x, y) = std::uint8_t(10 * y + 5);
  return frame;
}

TEST(DeinterlaceTest, BothFieldsLandOnTheHalfSizeLattice) {
  const ImageU8 frame = Ramp(8, 20);
  for (bool upper : {true, false}) {
    const ImageU8 field = ExtractField(frame, upper);
    ASSERT_EQ(field.width(), 4);
    ASSERT_EQ(field.height(), 10);
    // Picture line j covers frame rows [2j, 2j + 2): its centre is frame y = 2j + 1, where the
    // ramp is 10 (2j + 1). The first and last lines blend a clamped neighbour.
    for (int j = 1; j + 1 < field.height(); ++j)
      for (int i = 0; i < field.width(); ++i)
        EXPECT_EQ(field.at(i, j), 20 * j + 10) << "upper " << upper << " line " << j;
  }
}

TEST(DeinterlaceTest, EachFieldKeepsOnlyItsOwnLines) {
  // Even rows 0, odd rows 200: the upper field sees only 0, the lower only 200.
  ImageU8 frame(6, 8, 3);
  for (int y = 1; y < 8; y += 2)
    for (int x = 0; x < 6; ++x)
      for (int c = 0; c < 3; ++c) frame.at(x, y, c) = 200;
  const ImageU8 upper = ExtractField(frame, true), lower = ExtractField(frame, false);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(upper.at(i, j, 1), 0);
      EXPECT_EQ(lower.at(i, j, 1), 200);
    }
}

TEST(DeinterlaceTest, OddFramesAreAnError) {
  try {
    ExtractField(ImageU8(8, 7, 1), true);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("even size of at least 4x4, this one is 8x7"),
              std::string::npos);
  }
}

TEST(DeinterlaceTest, PictureSequenceStreamsFramesOrFieldsInTimeOrder) {
  const fs::path dir = fs::path(testing::TempDir()) / "picture_sequence";
  fs::create_directories(dir);
  for (int k = 0; k < 3; ++k) {
    ImageU8 frame(8, 6, 3);
    for (int y = 0; y < 6; ++y)
      for (int x = 0; x < 8; ++x)
        for (int c = 0; c < 3; ++c) frame.at(x, y, c) = std::uint8_t(40 * k + (y % 2) * 20 + c);
    WriteImage((dir / fmt::format("f{:03d}.png", k)).string(), frame);
  }
  RigCamera camera;
  camera.images_glob = (dir / "f*.png").string();
  PictureSequence progressive(camera, Interlacing::kProgressive);
  ASSERT_EQ(progressive.num_pictures(), 3);
  EXPECT_EQ(progressive.width(), 8);
  const ImageU8 frame1 = progressive.Picture(1);
  EXPECT_EQ(frame1.at(3, 1, 2), 40 + 20 + 2);  // untouched
  EXPECT_EQ(frame1.at(3, 2, 0), 40);

  PictureSequence bottom_first(camera, Interlacing::kBottomFirst);
  ASSERT_EQ(bottom_first.num_pictures(), 6);
  EXPECT_EQ(bottom_first.width(), 4);
  EXPECT_EQ(bottom_first.height(), 3);
  // Picture 2 is frame 1's first field, the lower one (odd rows: +20); picture 3 its upper one.
  EXPECT_EQ(bottom_first.Picture(2).at(1, 1, 0), 60);
  EXPECT_EQ(bottom_first.Picture(3).at(1, 1, 0), 40);
  PictureSequence top_first(camera, Interlacing::kTopFirst);
  EXPECT_EQ(top_first.Picture(2).at(1, 1, 0), 40);
}

}  // namespace
}  // namespace rayset::capture

#include "rayset/spiral/support_rect_json.h"

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "rayset/core/error.h"

namespace rayset::spiral {
namespace {

TEST(ReadSupportRects, ReadsCornersAndRejectsNonRectangles) {
  const std::string path = ::testing::TempDir() + "/spiral_rects.json";
  {
    std::ofstream out(path);
    out << R"({"rectangles": [{"corners": [[0,0,1],[2,0,1],[2,1,1],[0,1,1]], "resolution": [20, 10]}]})";
  }
  const std::vector<SupportRect> rects = ReadSupportRects(path);
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_EQ(rects[0].width_px, 20);
  EXPECT_NEAR((rects[0].rectangle.normal() - Vec3::UnitZ()).norm(), 0, 1e-12);
  {
    std::ofstream out(path);
    out << R"({"rectangles": [{"corners": [[0,0,1],[2,0,1],[2,1.5,1],[0,1,1]], "resolution": [20, 10]}]})";
  }
  EXPECT_THROW(ReadSupportRects(path), InputError);
  {
    std::ofstream out(path);
    out << R"({"rectangles": [{"corners": [[0,0,1],[2,0,1],[2,1,1],[0,1,1]]}]})";
  }
  EXPECT_THROW(ReadSupportRects(path), InputError);
  EXPECT_THROW(ReadSupportRects(path + ".missing"), InputError);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace rayset::spiral

#include "rayset/render/filter_gallery.h"

#include <gtest/gtest.h>

#include "rayset/core/error.h"
#include "rayset/render/light_slab_layout.h"

namespace rayset::render {
namespace {

TEST(FilterGalleryTest, RendersPlainThenEachFilterAndTilesThem) {
  LightSlabLayout layout;
  layout.uv_samples = 4;
  layout.st_samples = 24;
  const raysets::LightSlab slab = MakeLightSlab(layout);
  AttributeStore store(slab.lattice().size());
  AttributeChannel& color = store.Add(channel::kColor, 3);
  for (std::int64_t i = 0; i < store.num_samples(); ++i) {
    const Params p = slab.lattice().ParamsAt(i);
    color.at(i)[0] = float(0.5 + 0.3 * std::sin(8 * p[2]));
    color.at(i)[1] = float(0.5 + 0.3 * std::cos(6 * p[3]));
    color.at(i)[2] = float(0.5 + p[0] + 2 * p[1]);
  }
  const LightSlabRenderer renderer(slab, store);
  const PinholeCamera camera = SlabCentreCamera(slab, 40, 30);
  const std::vector<GalleryTile> tiles = RenderFilterGallery(renderer, camera);
  ASSERT_EQ(tiles.size(), 6u);
  EXPECT_EQ(tiles[0].label, "plain");
  EXPECT_EQ(tiles[3].label, "ripple-h");
  // Every filter changes the picture.
  for (std::size_t i = 1; i < tiles.size(); ++i) {
    double difference = 0;
    for (int y = 0; y < 30; ++y)
      for (int x = 0; x < 40; ++x)
        difference += std::abs(tiles[i].color.at(x, y, 0) - tiles[0].color.at(x, y, 0)) +
                      std::abs(tiles[i].color.at(x, y, 2) - tiles[0].color.at(x, y, 2));
    EXPECT_GT(difference, 1.0) << tiles[i].label;
  }
  const ImageU8 sheet = ComposeGallery(tiles, 3);
  EXPECT_EQ(sheet.width(), 3 * 40 + 4 * 4);
  EXPECT_EQ(sheet.height(), 2 * 30 + 3 * 4);
  EXPECT_THROW(RenderFilterGallery(renderer, camera, {"swirl"}), InputError);
  EXPECT_THROW(ComposeGallery({}), InputError);
}

}  // namespace
}  // namespace rayset::render

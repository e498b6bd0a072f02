#include "rayset/render/filter_gallery.h"

#include <opencv2/imgproc.hpp>

#include "rayset/core/error.h"
#include "rayset/core/io/image_io.h"
#include "rayset/edit/filter_spec.h"

namespace rayset::render {

std::vector<std::string> DefaultGalleryFilters() {
  return {"random", "wide-angle", "ripple-h", "ripple-v", "ripple-circular"};
}

std::vector<GalleryTile> RenderFilterGallery(const LightSlabRenderer& renderer,
                                             const PinholeCamera& camera,
                                             const std::vector<std::string>& filter_specs,
                                             const LightSlabRenderOptions& base) {
  std::vector<edit::DistortionFilterPtr> filters;
  for (const std::string& text : filter_specs)
    filters.push_back(
        edit::MakeDistortionFilter(edit::ParseFilterSpec(text), renderer.slab().lattice()));
  std::vector<GalleryTile> tiles;
  LightSlabRenderOptions options = base;
  options.filter = nullptr;
  BackwardRendering plain = renderer.Render(camera, options);
  CheckInput(plain.covered_pixels > 0, "the gallery camera sees nothing of the light slab");
  tiles.push_back({"plain", std::move(plain.color)});
  for (std::size_t i = 0; i < filters.size(); ++i) {
    options.filter = filters[i];
    tiles.push_back({filter_specs[i], renderer.Render(camera, options).color});
  }
  return tiles;
}

ImageU8 ComposeGallery(const std::vector<GalleryTile>& tiles, int columns) {
  CheckInput(!tiles.empty(), "a gallery needs at least one picture");
  CheckInput(columns >= 1, "a gallery needs at least one column, not {}", columns);
  const int w = tiles.front().color.width(), h = tiles.front().color.height();
  for (const GalleryTile& tile : tiles)
    CheckInput(tile.color.width() == w && tile.color.height() == h && tile.color.channels() == 3,
               "gallery picture '{}' is {}x{}, the first is {}x{}", tile.label, tile.color.width(),
               tile.color.height(), w, h);
  constexpr int kGap = 4;
  const int cols = std::min(columns, int(tiles.size()));
  const int rows = (int(tiles.size()) + cols - 1) / cols;
  ImageU8 out(cols * w + (cols + 1) * kGap, rows * h + (rows + 1) * kGap, 3, 255);
  cv::Mat canvas = ToMat(out);
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const int x = kGap + int(i % cols) * (w + kGap), y = kGap + int(i / cols) * (h + kGap);
    const ImageU8 srgb = LinearToSrgb8(tiles[i].color);
    ToMat(srgb).copyTo(canvas(cv::Rect(x, y, w, h)));
    const double scale = std::max(0.35, h / 400.0);
    const cv::Point corner(x + 6, y + int(20 * scale) + 4);
    cv::putText(canvas, tiles[i].label, corner, cv::FONT_HERSHEY_SIMPLEX, scale,
                cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(canvas, tiles[i].label, corner, cv::FONT_HERSHEY_SIMPLEX, scale,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  return out;
}

}  // namespace rayset::render

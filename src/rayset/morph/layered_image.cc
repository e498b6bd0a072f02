#include "rayset/morph/layered_image.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "rayset/core/parallel.h"
#include "rayset/morph/region_scanline.h"

namespace rayset::morph {
namespace {

const PolygonWithHoles& Shape(const MorphRegion& region, MorphSide side) {
  return side == MorphSide::kA ? region.a : region.b;
}

// For each pixel, the region of `layer` (its index in layer.regions) that holds it in `side`'s
// coordinates, by region priority; −1 outside the layer's support area.
ImageI32 LayerRegionLabels(const MorphLayer& layer, MorphSide side, int width, int height) {
  std::vector<PolygonWithHoles> shapes;
  std::vector<int> priorities;
  for (const MorphRegion& region : layer.regions) {
    shapes.push_back(Shape(region, side));
    priorities.push_back(region.priority);
  }
  return AssignRegionsByScanline(shapes, priorities, width, height);
}

// Raises the support of `target` (one layer of reference `side`) where the other reference shows
// the same part of the layer with more confidence, and copies its colour there.
void TakeFromOther(const MorphLayer& layer, MorphSide side, const ImageF& other_image,
                   const ImageF& other_support, const FieldWarpOptions& warp_options,
                   ImageF& colour, ImageF& support) {
  const MorphSide other = side == MorphSide::kA ? MorphSide::kB : MorphSide::kA;
  const ImageI32 labels = LayerRegionLabels(layer, side, colour.width(), colour.height());
  std::vector<RegionWarp> warps;
  for (const MorphRegion& region : layer.regions) {
    const bool a = side == MorphSide::kA;
    warps.emplace_back(Shape(region, side), a ? region.features_a : region.features_b,
                       Shape(region, other), a ? region.features_b : region.features_a,
                       warp_options);
  }
  const int width = colour.width(), height = colour.height();
  ParallelFor(0, height, [&](std::int64_t y) {
    for (int x = 0; x < width; ++x) {
      const int r = labels.at(x, int(y));
      if (r < 0) continue;
      const Point2 g = warps[r].Map(Point2(x + 0.5, y + 0.5));
      if (g.x() < 0 || g.y() < 0 || g.x() >= width || g.y() >= height) continue;
      float s = 0;
      other_support.SampleBilinear(g.x(), g.y(), &s);
      if (s <= support.at(x, int(y))) continue;
      support.at(x, int(y)) = s;
      other_image.SampleBilinear(g.x(), g.y(), colour.pixel(x, int(y)));
    }
  });
}

}  // namespace

void LayeredImageOptions::Check() const {
  CheckInput(erosion_sigma_px >= 0 && std::isfinite(erosion_sigma_px),
             "erosion sigma {} px must be >= 0", erosion_sigma_px);
  fit.Check();
  warp.Check();
}

std::vector<ImageF> VisibleAreas(const MorphRegions& regions, MorphSide side, int width,
                                 int height) {
  // The frontmost layer at each pixel: every region ranked by its layer, front first.
  std::vector<PolygonWithHoles> shapes;
  std::vector<int> priorities, layer_of;
  for (std::size_t n = 0; n < regions.layers.size(); ++n) {
    for (const MorphRegion& region : regions.layers[n].regions) {
      shapes.push_back(Shape(region, side));
      priorities.push_back(-int(n));
      layer_of.push_back(int(n));
    }
  }
  const ImageI32 front = AssignRegionsByScanline(shapes, priorities, width, height);
  std::vector<ImageF> visible;
  for (std::size_t n = 0; n < regions.layers.size(); ++n) visible.emplace_back(width, height, 1);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (front.at(x, y) >= 0) visible[layer_of[front.at(x, y)]].at(x, y) = 1.f;
  return visible;
}

ImageF ErodeSupport(const ImageF& visible, double sigma_px) {
  ImageF support = visible.Clone();
  if (sigma_px > 0) {
    cv::Mat blurred;
    cv::GaussianBlur(ToMat(visible), blurred, cv::Size(), sigma_px, sigma_px, cv::BORDER_REPLICATE);
    for (int y = 0; y < visible.height(); ++y)
      for (int x = 0; x < visible.width(); ++x)
        support.at(x, y) = visible.at(x, y) > 0 ? blurred.at<float>(y, x) : 0.f;
  }
  return support;
}

LayeredImagePair BuildLayeredImages(const ImageF& image_a, const ImageF& image_b,
                                    const MorphRegions& regions,
                                    const LayeredImageOptions& options) {
  options.Check();
  CheckInput(image_a.width() == image_b.width() && image_a.height() == image_b.height() &&
                 image_a.channels() == image_b.channels(),
             "images differ in size: {}x{}x{} and {}x{}x{}", image_a.width(), image_a.height(),
             image_a.channels(), image_b.width(), image_b.height(), image_b.channels());
  const int width = image_a.width(), height = image_a.height();
  LayeredImagePair pair;
  for (auto [side, out] : {std::pair{MorphSide::kA, &pair.a}, std::pair{MorphSide::kB, &pair.b}}) {
    out->visible = VisibleAreas(regions, side, width, height);
    for (const ImageF& t : out->visible)
      out->support.push_back(ErodeSupport(t, options.erosion_sigma_px));
  }
  for (std::size_t n = 0; n < regions.layers.size(); ++n) {
    ImageF colour_a = image_a.Clone(), colour_b = image_b.Clone();
    ImageF support_a = pair.a.support[n].Clone(), support_b = pair.b.support[n].Clone();
    if (regions.FillsFromBoth(int(n))) {
      // Each side takes from the other's own visible part (its support before this exchange).
      TakeFromOther(regions.layers[n], MorphSide::kA, image_b, pair.b.support[n], options.warp,
                    colour_a, support_a);
      TakeFromOther(regions.layers[n], MorphSide::kB, image_a, pair.a.support[n], options.warp,
                    colour_b, support_b);
    }
    pair.a.layers.push_back(HierarchicalPolynomialFit(colour_a, support_a, options.fit));
    pair.b.layers.push_back(HierarchicalPolynomialFit(colour_b, support_b, options.fit));
    pair.a.support[n] = std::move(support_a);
    pair.b.support[n] = std::move(support_b);
  }
  return pair;
}

ImageF UnitFloatFromU8(const ImageU8& image) {
  ImageF out(image.width(), image.height(), image.channels());
  for (int y = 0; y < image.height(); ++y)
    for (int i = 0; i < image.width() * image.channels(); ++i)
      out.row(y)[i] = image.row(y)[i] / 255.f;
  return out;
}

ImageU8 U8FromUnitFloat(const ImageF& image) {
  ImageU8 out(image.width(), image.height(), image.channels());
  for (int y = 0; y < image.height(); ++y)
    for (int i = 0; i < image.width() * image.channels(); ++i)
      out.row(y)[i] = std::uint8_t(std::lround(255.f * std::clamp(image.row(y)[i], 0.f, 1.f)));
  return out;
}

}  // namespace rayset::morph

#include "rayset/morph/layer_morph.h"

#include <vector>

#include "rayset/core/parallel.h"
#include "rayset/morph/cross_dissolve.h"

namespace rayset::morph {

void LayerMorphOptions::Check() const {
  layers.Check();
  warp.Check();
}

LayerMorph::LayerMorph(const ImageU8& a, const ImageU8& b, MorphRegions regions,
                       const LayerMorphOptions& options)
    : a_(UnitFloatFromU8(a)),
      b_(UnitFloatFromU8(b)),
      regions_(std::move(regions)),
      options_(options) {
  options.Check();
  ValidateMorphRegions(regions_);
  layered_ = BuildLayeredImages(a_, b_, regions_, options_.layers);
}

ImageI32 LayerMorph::RegionsAt(double t) const {
  CheckMorphT(t);
  std::vector<PolygonWithHoles> shapes;
  std::vector<int> priorities;
  for (const MorphLayer& layer : regions_.layers) {
    for (const MorphRegion& region : layer.regions) {
      shapes.push_back(region.ShapeAt(t, options_.outline));
      priorities.push_back(region.priority);
    }
  }
  return AssignRegionsByScanline(shapes, priorities, a_.width(), a_.height());
}

ImageU8 LayerMorph::Render(double t) const {
  // Calculate the position of every region R_j from R_j^0 and R_j^1, and its two warps.
  const ImageI32 labels = RegionsAt(t);
  std::vector<int> layer_of;
  std::vector<RegionWarp> w0, w1;
  for (std::size_t n = 0; n < regions_.layers.size(); ++n) {
    for (const MorphRegion& region : regions_.layers[n].regions) {
      const PolygonWithHoles shape = region.ShapeAt(t, options_.outline);
      const std::vector<Segment2> features = region.FeaturesAt(t);
      w0.emplace_back(shape, features, region.a, region.features_a, options_.warp);
      w1.emplace_back(shape, features, region.b, region.features_b, options_.warp);
      layer_of.push_back(int(n));
    }
  }
  const int width = a_.width(), height = a_.height(), nc = a_.channels();
  ImageF out(width, height, nc);
  ParallelFor(0, height, [&](std::int64_t y) {
    std::vector<float> c0(nc), c1(nc);
    for (int x = 0; x < width; ++x) {
      const int m = labels.at(x, int(y));
      const Point2 h(x + 0.5, y + 0.5);
      if (m < 0) {
        a_.SampleBilinear(h.x(), h.y(), c0.data());
        b_.SampleBilinear(h.x(), h.y(), c1.data());
      } else {
        // Eq. 4-19 on the layer images I_n^0 and I_n^1 of the region's layer.
        const int n = layer_of[m];
        const Point2 p0 = w0[m].Map(h), p1 = w1[m].Map(h);
        layered_.a.layers[n].SampleBilinear(p0.x(), p0.y(), c0.data());
        layered_.b.layers[n].SampleBilinear(p1.x(), p1.y(), c1.data());
      }
      for (int c = 0; c < nc; ++c) out.at(x, int(y), c) = float(c0[c] + (c1[c] - c0[c]) * t);
    }
  });
  return U8FromUnitFloat(out);
}

}  // namespace rayset::morph

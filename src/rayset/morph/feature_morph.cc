#include "rayset/morph/feature_morph.h"

#include "rayset/core/parallel.h"
#include "rayset/morph/cross_dissolve.h"
#include "rayset/morph/layered_image.h"

namespace rayset::morph {

std::vector<Segment2> AllControlSegments(const MorphRegions& regions, double t) {
  std::vector<Segment2> segments;
  for (const MorphLayer& layer : regions.layers) {
    for (const MorphRegion& region : layer.regions) {
      const std::vector<Segment2> boundary = region.ShapeAt(t).BoundarySegments();
      const std::vector<Segment2> features = region.FeaturesAt(t);
      segments.insert(segments.end(), boundary.begin(), boundary.end());
      segments.insert(segments.end(), features.begin(), features.end());
    }
  }
  return segments;
}

ImageU8 FeatureMorph(const ImageU8& a, const ImageU8& b, const MorphRegions& regions, double t,
                     const FieldWarpOptions& options) {
  CheckMorphT(t);
  CheckInput(a.width() == b.width() && a.height() == b.height() && a.channels() == b.channels(),
             "images differ in size: {}x{}x{} and {}x{}x{}", a.width(), a.height(), a.channels(),
             b.width(), b.height(), b.channels());
  const std::vector<Segment2> at_t = AllControlSegments(regions, t);
  const FieldWarp w0(at_t, AllControlSegments(regions, 0), options);
  const FieldWarp w1(at_t, AllControlSegments(regions, 1), options);
  const ImageF fa = UnitFloatFromU8(a), fb = UnitFloatFromU8(b);
  const int nc = a.channels();
  ImageF out(a.width(), a.height(), nc);
  ParallelFor(0, a.height(), [&](std::int64_t y) {
    std::vector<float> c0(nc), c1(nc);
    for (int x = 0; x < a.width(); ++x) {
      const Point2 h(x + 0.5, y + 0.5);
      const Point2 p0 = w0.Map(h), p1 = w1.Map(h);
      fa.SampleBilinear(p0.x(), p0.y(), c0.data());
      fb.SampleBilinear(p1.x(), p1.y(), c1.data());
      for (int c = 0; c < nc; ++c) out.at(x, int(y), c) = float((1 - t) * c0[c] + t * c1[c]);
    }
  });
  return U8FromUnitFloat(out);
}

}  // namespace rayset::morph

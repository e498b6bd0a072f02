#include "rayset/edit/local_reshading.h"

#include <cmath>
#include <limits>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"

namespace rayset::edit {
namespace {

constexpr std::int64_t kChunk = 1 << 14;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Calls visit(index, u) for every lattice sample, chunks of samples in parallel.
template <typename Visit>
void ForEachSampleParallel(const Lattice& lattice, const Visit& visit) {
  const std::int64_t n = lattice.size();
  ParallelFor(0, (n + kChunk - 1) / kChunk, [&](std::int64_t chunk) {
    const std::int64_t end = std::min(n, (chunk + 1) * kChunk);
    for (std::int64_t i = chunk * kChunk; i < end; ++i) visit(i, lattice.ParamsAt(i));
  });
}

AttributeChannel& ColorChannel(AttributeStore& store, const std::string& who) {
  AttributeChannel& color = store.Get(channel::kColor);
  CheckInput(color.components == 3, "filter '{}': the colour channel has {} components, not 3", who,
             color.components);
  return color;
}

}  // namespace

ParamRegion ParamRegion::Everything(int dimension) {
  return {Params::Constant(dimension, -kInf), Params::Constant(dimension, kInf)};
}

bool ParamRegion::Contains(const Params& u) const {
  for (int i = 0; i < int(u.size()); ++i)
    if (!(u[i] >= lo[i] && u[i] <= hi[i])) return false;
  return true;
}

void ParamRegion::Check(int dimension, const std::string& who) const {
  CheckInput(lo.size() == dimension && hi.size() == dimension,
             "{}: the region has {} coordinates, the rayset {}", who, lo.size(), dimension);
  for (int i = 0; i < dimension; ++i)
    CheckInput(lo[i] <= hi[i], "{}: the region's axis {} runs from {} to {}", who, i, lo[i], hi[i]);
}

PaintFilter::PaintFilter(ParamRegion region, const Vec3& paint_rgb, double opacity)
    : region_(std::move(region)), paint_rgb_(paint_rgb), opacity_(opacity) {
  CheckInput(paint_rgb.allFinite(), "filter 'paint': the colour is not finite");
  CheckInput(opacity >= 0 && opacity <= 1, "filter 'paint': opacity must be in [0, 1], not {}",
             opacity);
}

void PaintFilter::Apply(const Rayset& rayset, AttributeStore& store) const {
  CheckStoreMatches(rayset, store, "filter 'paint'");
  region_.Check(rayset.dimension(), "filter 'paint'");
  AttributeChannel& color = ColorChannel(store, name());
  const float a = float(opacity_);
  const Eigen::Vector3f paint = paint_rgb_.cast<float>();
  ForEachSampleParallel(rayset.lattice(), [&](std::int64_t i, const Params& u) {
    if (!region_.Contains(u)) return;
    float* c = color.at(i);
    for (int k = 0; k < 3; ++k) c[k] = (1 - a) * c[k] + a * paint[k];
  });
}

CutOutFilter::CutOutFilter(ParamRegion region, const Vec3& background_rgb)
    : region_(std::move(region)), background_rgb_(background_rgb) {
  CheckInput(background_rgb.allFinite(), "filter 'cut': the background colour is not finite");
}

void CutOutFilter::Apply(const Rayset& rayset, AttributeStore& store) const {
  CheckStoreMatches(rayset, store, "filter 'cut'");
  region_.Check(rayset.dimension(), "filter 'cut'");
  AttributeChannel& color = ColorChannel(store, name());
  AttributeChannel* depth = store.Has(channel::kDepth) ? &store.Get(channel::kDepth) : nullptr;
  AttributeChannel* normal = store.Has(channel::kNormal) ? &store.Get(channel::kNormal) : nullptr;
  AttributeChannel* id = store.Has(channel::kObjectId) ? &store.Get(channel::kObjectId) : nullptr;
  const Eigen::Vector3f background = background_rgb_.cast<float>();
  ForEachSampleParallel(rayset.lattice(), [&](std::int64_t i, const Params& u) {
    if (!region_.Contains(u)) return;
    for (int k = 0; k < 3; ++k) color.at(i)[k] = background[k];
    if (depth) depth->at(i)[0] = std::numeric_limits<float>::infinity();
    if (normal)
      for (int k = 0; k < normal->components; ++k) normal->at(i)[k] = 0;
    if (id) id->at(i)[0] = -1;
  });
}

void RelightOptions::Check() const {
  CheckInput(position.allFinite(), "filter 'relight': the light position is not finite");
  CheckInput(light_rgb.allFinite() && light_rgb.minCoeff() >= 0,
             "filter 'relight': the light colour must be finite and >= 0");
  CheckInput(std::isfinite(ambient) && ambient >= 0,
             "filter 'relight': ambient must be >= 0, not {}", ambient);
}

RelightFilter::RelightFilter(const RelightOptions& options) : options_(options) {
  options_.Check();
}

void RelightFilter::Apply(const Rayset& rayset, AttributeStore& store) const {
  CheckStoreMatches(rayset, store, "filter 'relight'");
  CheckInput(store.Has(channel::kDepth),
             "filter 'relight' needs stored depth; this rayset has none");
  AttributeChannel& color = ColorChannel(store, name());
  const AttributeChannel& depth = store.Get(channel::kDepth);
  const AttributeChannel* normal =
      store.Has(channel::kNormal) ? &store.Get(channel::kNormal) : nullptr;
  CheckInput(normal == nullptr || normal->components == 3,
             "filter 'relight': the normal channel has {} components, not 3",
             normal ? normal->components : 0);
  ForEachSampleParallel(rayset.lattice(), [&](std::int64_t i, const Params& u) {
    const double distance = depth.at(i)[0];
    if (!std::isfinite(distance)) return;
    const Ray ray = rayset.Support(u);
    const Vec3 to_light = options_.position - ray.At(distance);
    const double d2 = to_light.squaredNorm();
    double cosine = 1;
    if (normal) {
      Vec3 n(normal->at(i)[0], normal->at(i)[1], normal->at(i)[2]);
      if (n.dot(ray.direction) > 0) n = -n;
      cosine = std::max(0.0, n.dot(to_light) / std::sqrt(d2));
    }
    float* c = color.at(i);
    for (int k = 0; k < 3; ++k)
      c[k] = float(c[k] * (options_.ambient + options_.light_rgb[k] * cosine / d2));
  });
}

}  // namespace rayset::edit

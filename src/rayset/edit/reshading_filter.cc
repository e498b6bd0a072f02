#include "rayset/edit/reshading_filter.h"

#include <algorithm>
#include <cmath>

#include "rayset/core/error.h"
#include "rayset/core/parallel.h"

namespace rayset::edit {
namespace {

// Samples per parallel chunk of a pass over a store.
constexpr std::int64_t kChunk = 1 << 16;

}  // namespace

void CheckStoreMatches(const Rayset& rayset, const AttributeStore& store, const std::string& who) {
  CheckInput(store.num_samples() == rayset.lattice().size(),
             "{}: the attribute store holds {} samples, the rayset has {}", who,
             store.num_samples(), rayset.lattice().size());
}

void GlobalReshadingFilter::Apply(const Rayset& rayset, AttributeStore& store) const {
  CheckStoreMatches(rayset, store, "filter '" + name() + "'");
  AttributeChannel& color = store.Get(channel::kColor);
  CheckInput(color.components == 3, "filter '{}': the colour channel has {} components, not 3",
             name(), color.components);
  const std::int64_t n = store.num_samples();
  ParallelFor(0, (n + kChunk - 1) / kChunk, [&](std::int64_t chunk) {
    const std::int64_t begin = chunk * kChunk;
    Map(color.at(begin), std::min(kChunk, n - begin));
  });
}

GammaFilter::GammaFilter(double gamma) : inv_gamma_(1.0 / gamma) {
  CheckInput(std::isfinite(gamma) && gamma > 0, "filter 'gamma': gamma must be > 0, not {}", gamma);
}

void GammaFilter::Map(float* rgb, std::int64_t count) const {
  const float exponent = float(inv_gamma_);
  for (std::int64_t i = 0; i < 3 * count; ++i) rgb[i] = std::pow(std::max(rgb[i], 0.f), exponent);
}

BrightnessContrastFilter::BrightnessContrastFilter(double brightness, double contrast)
    : brightness_(float(brightness)), contrast_(float(contrast)) {
  CheckInput(std::isfinite(brightness), "filter 'brightness-contrast': brightness {} is not finite",
             brightness);
  CheckInput(std::isfinite(contrast) && contrast >= 0,
             "filter 'brightness-contrast': contrast must be >= 0, not {}", contrast);
}

void BrightnessContrastFilter::Map(float* rgb, std::int64_t count) const {
  for (std::int64_t i = 0; i < 3 * count; ++i)
    rgb[i] = (rgb[i] - 0.5f) * contrast_ + 0.5f + brightness_;
}

ColorMatrixFilter::ColorMatrixFilter(const Mat3& matrix) : matrix_(matrix) {
  CheckInput(matrix.allFinite(), "filter 'color-matrix': the matrix has non-finite entries");
}

void ColorMatrixFilter::Map(float* rgb, std::int64_t count) const {
  const Eigen::Matrix3f m = matrix_.cast<float>();
  for (std::int64_t i = 0; i < count; ++i) {
    Eigen::Map<Eigen::Vector3f> c(rgb + 3 * i);
    c = m * Eigen::Vector3f(c);
  }
}

LookupTableFilter::LookupTableFilter(std::vector<float> table) : table_(std::move(table)) {
  CheckInput(table_.size() >= 2, "filter 'lut': the table needs at least 2 entries, it has {}",
             table_.size());
  CheckInput(std::all_of(table_.begin(), table_.end(), [](float v) { return std::isfinite(v); }),
             "filter 'lut': the table has non-finite entries");
}

void LookupTableFilter::Map(float* rgb, std::int64_t count) const {
  const int last = int(table_.size()) - 1;
  for (std::int64_t i = 0; i < 3 * count; ++i) {
    const float x = std::clamp(rgb[i], 0.f, 1.f) * float(last);
    const int i0 = std::min(int(x), last - 1);
    const float a = x - float(i0);
    rgb[i] = table_[i0] + a * (table_[i0 + 1] - table_[i0]);
  }
}

void ApplyReshading(const std::vector<ReshadingFilterPtr>& filters, const Rayset& rayset,
                    AttributeStore& store) {
  for (const ReshadingFilterPtr& filter : filters) filter->Apply(rayset, store);
}

}  // namespace rayset::edit

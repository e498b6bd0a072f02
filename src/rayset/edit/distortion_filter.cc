#include "rayset/edit/distortion_filter.h"

#include <algorithm>

#include "rayset/core/error.h"

namespace rayset::edit {

Params DistortionFilter::operator()(const Params& u) const {
  CheckFilterDimension(*this, int(u.size()));
  Params out = u;
  Apply(out.data(), 1, int(out.size()));
  return out;
}

ComposedFilter::ComposedFilter(std::vector<DistortionFilterPtr> filters)
    : filters_(std::move(filters)) {
  for (const DistortionFilterPtr& filter : filters_)
    CheckInput(filter != nullptr, "a composed distortion filter got an empty filter");
}

std::string ComposedFilter::name() const {
  if (filters_.empty()) return "identity";
  std::string joined;
  for (const DistortionFilterPtr& filter : filters_) {
    if (!joined.empty()) joined += '+';
    joined += filter->name();
  }
  return joined;
}

int ComposedFilter::min_dimension() const {
  int dimension = 1;
  for (const DistortionFilterPtr& filter : filters_)
    dimension = std::max(dimension, filter->min_dimension());
  return dimension;
}

void ComposedFilter::Apply(double* points, std::int64_t count, int dimension) const {
  for (const DistortionFilterPtr& filter : filters_) filter->Apply(points, count, dimension);
}

void CheckFilterDimension(const DistortionFilter& filter, int dimension) {
  CheckInput(dimension >= filter.min_dimension(),
             "filter '{}' needs a rayset of at least {} dimensions, this one has {}", filter.name(),
             filter.min_dimension(), dimension);
}

}  // namespace rayset::edit

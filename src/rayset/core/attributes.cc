#include "rayset/core/attributes.h"

#include <algorithm>
#include <utility>

#include "rayset/core/error.h"

namespace rayset {

AttributeChannel& AttributeStore::Add(const std::string& name, int components, float fill) {
  CheckInput(!Has(name), "attribute channel '{}' exists already", name);
  CheckInput(components > 0, "attribute channel '{}' needs components > 0", name);
  channels_.push_back(
      {name, components, std::vector<float>(std::size_t(num_samples_) * components, fill)});
  return channels_.back();
}

bool AttributeStore::Has(const std::string& name) const {
  return std::any_of(channels_.begin(), channels_.end(),
                     [&](const AttributeChannel& c) { return c.name == name; });
}

AttributeChannel& AttributeStore::Get(const std::string& name) {
  return const_cast<AttributeChannel&>(std::as_const(*this).Get(name));
}

const AttributeChannel& AttributeStore::Get(const std::string& name) const {
  for (const AttributeChannel& c : channels_)
    if (c.name == name) return c;
  throw InputError("no attribute channel '" + name + "'");
}

}  // namespace rayset

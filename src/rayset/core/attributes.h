#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace rayset {

// Names of the channels the modules agree on.
namespace channel {
inline constexpr const char* kColor = "color";         // 3 components, linear [0, 1] RGB
inline constexpr const char* kDepth = "depth";         // 1: distance along the ray; +inf: none
inline constexpr const char* kNormal = "normal";       // 3: unit world normal at the hit
inline constexpr const char* kObjectId = "object_id";  // 1: scene object index; −1: none
}  // namespace channel

// One attribute channel: `components` floats for every sample of a lattice.
struct AttributeChannel {
  std::string name;
  int components = 1;
  std::vector<float> values;

  float* at(std::int64_t sample) { return values.data() + sample * components; }
  const float* at(std::int64_t sample) const { return values.data() + sample * components; }
};

// The attribute function A: U → T of a sampled rayset (Eq. 3-3), stored per lattice sample as
// any number of named channels (colour, depth, normal, …). A channel never moves once added: the
// references Add and Get return stay valid while the store lives (later Adds included), so a
// caller may hold one channel while it adds the next.
class AttributeStore {
 public:
  AttributeStore() = default;
  explicit AttributeStore(std::int64_t num_samples) : num_samples_(num_samples) {}

  std::int64_t num_samples() const { return num_samples_; }
  // Adds a channel filled with `fill`; throws InputError if the name is taken.
  AttributeChannel& Add(const std::string& name, int components, float fill = 0.f);
  bool Has(const std::string& name) const;
  // Throws InputError when the channel does not exist.
  AttributeChannel& Get(const std::string& name);
  const AttributeChannel& Get(const std::string& name) const;
  const std::deque<AttributeChannel>& channels() const { return channels_; }

 private:
  std::int64_t num_samples_ = 0;
  // A deque, not a vector: push_back keeps references to the existing elements valid.
  std::deque<AttributeChannel> channels_;
};

}  // namespace rayset

#include "rayset/scene/rayset_sampler.h"

#include <algorithm>
#include <limits>
#include <memory>

#include "rayset/core/limits.h"
#include "rayset/core/parallel.h"
#include "rayset/core/progress.h"

namespace rayset::scene {

AttributeStore SampleRayset(const Scene& scene, const Rayset& rayset, const ShadingOptions& shading,
                            const char* progress_label) {
  shading.Check();
  const Lattice& lattice = rayset.lattice();
  const std::int64_t count = lattice.size();
  CheckInput(count <= kMaxTracedSamples,
             "{} rays to trace exceed the limit of {} (2^27) samples held in memory", count,
             kMaxTracedSamples);
  AttributeStore store(count);
  store.Add(channel::kColor, 3, 0.f);
  store.Add(channel::kDepth, 1, std::numeric_limits<float>::infinity());
  store.Add(channel::kNormal, 3, 0.f);
  store.Add(channel::kObjectId, 1, -1.f);
  // References taken once all channels exist (adding one may move the others).
  AttributeChannel& color = store.Get(channel::kColor);
  AttributeChannel& depth = store.Get(channel::kDepth);
  AttributeChannel& normal = store.Get(channel::kNormal);
  AttributeChannel& object_id = store.Get(channel::kObjectId);
  // Blocks of samples amortise the per-task cost of the dynamic schedule.
  constexpr std::int64_t kBlock = 1024;
  const std::int64_t blocks = (count + kBlock - 1) / kBlock;
  std::unique_ptr<Progress> progress;
  if (progress_label[0] != '\0') progress = std::make_unique<Progress>(progress_label, blocks);
  ParallelFor(0, blocks, [&](std::int64_t block) {
    const std::int64_t end = std::min(count, (block + 1) * kBlock);
    for (std::int64_t index = block * kBlock; index < end; ++index) {
      const RaySample sample = scene.Trace(rayset.Support(lattice.ParamsAt(index)), shading);
      for (int c = 0; c < 3; ++c) {
        color.at(index)[c] = float(sample.color[c]);
        normal.at(index)[c] = float(sample.normal[c]);
      }
      if (sample.object_id >= 0) depth.at(index)[0] = float(sample.depth_m);
      object_id.at(index)[0] = float(sample.object_id);
    }
    if (progress) progress->Advance();
  });
  return store;
}

}  // namespace rayset::scene

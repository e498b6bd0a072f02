#pragma once

#include <cstdint>

namespace rayset {

// Sets the number of worker threads of ParallelFor (0: one per core); throws InputError beyond
// [0, kMaxThreads] (core/limits.h).
void SetNumThreads(int threads);
int NumThreads();

// Calls body(i) for i in [begin, end) on the worker threads, in chunks handed out dynamically.
// Results are deterministic as long as iterations write disjoint outputs.
template <typename Body>
void ParallelFor(std::int64_t begin, std::int64_t end, const Body& body) {
#pragma omp parallel for schedule(dynamic, 1) num_threads(NumThreads())
  for (std::int64_t i = begin; i < end; ++i) body(i);
}

}  // namespace rayset

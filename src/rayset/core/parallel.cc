#include "rayset/core/parallel.h"

#include <omp.h>

#include "rayset/core/limits.h"

namespace rayset {
namespace {
int g_num_threads = 0;
}  // namespace

void SetNumThreads(int threads) {
  CheckInput(threads >= 0 && threads <= kMaxThreads, "{} threads: must lie in [0, {}]", threads,
             kMaxThreads);
  g_num_threads = threads;
}

int NumThreads() { return g_num_threads > 0 ? g_num_threads : omp_get_num_procs(); }

}  // namespace rayset

#include "rayset/core/parallel.h"

#include <omp.h>

namespace rayset {
namespace {
int g_num_threads = 0;
}  // namespace

void SetNumThreads(int threads) { g_num_threads = threads < 0 ? 0 : threads; }

int NumThreads() { return g_num_threads > 0 ? g_num_threads : omp_get_num_procs(); }

}  // namespace rayset

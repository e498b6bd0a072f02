#include "rayset/core/progress.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

namespace rayset {
namespace {

// Several threads advancing one enabled Progress past its first print: the ThreadSanitizer build
// (make check-sanitizers) reports a race here if the print throttle is read outside the lock.
TEST(ProgressTest, ConcurrentAdvancesPastTheFirstPrint) {
  Progress::SetEnabled(true);
  {
    Progress progress("progress test", 1 << 30);
    const auto stop = std::chrono::steady_clock::now() + std::chrono::milliseconds(1700);
    std::vector<std::thread> workers;
    std::vector<long> advances(4, 0);
    for (int t = 0; t < 4; ++t)
      workers.emplace_back([&, t] {
        while (std::chrono::steady_clock::now() < stop) {
          progress.Advance();
          ++advances[t];
        }
      });
    for (std::thread& worker : workers) worker.join();
    for (long n : advances) EXPECT_GT(n, 0);
  }
  Progress::SetEnabled(false);
}

}  // namespace
}  // namespace rayset

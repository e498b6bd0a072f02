#include "rayset/core/progress.h"

#include <fcntl.h>
#include <pty.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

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

using namespace std::chrono_literals;

// Runs `work` with stderr on `fd`, progress enabled.
template <typename Work>
void WithStderrOn(int fd, Work work) {
  std::fflush(stderr);
  const int saved = dup(STDERR_FILENO);
  dup2(fd, STDERR_FILENO);
  Progress::SetEnabled(true);
  work();
  Progress::SetEnabled(false);
  std::fflush(stderr);
  dup2(saved, STDERR_FILENO);
  close(saved);
}

// Ten steps over `duration`.
void Work(std::chrono::milliseconds duration) {
  Progress progress("work", 10);
  for (int i = 0; i < 10; ++i) {
    std::this_thread::sleep_for(duration / 10);
    progress.Advance();
  }
}

std::string StderrIntoAFile(std::chrono::milliseconds duration) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "rayset_progress_test.log").string();
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  WithStderrOn(fd, [&] { Work(duration); });
  close(fd);
  std::ifstream file(path);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

TEST(ProgressTest, IntoALogOnlyTheFinalLine) {
  const std::string log = StderrIntoAFile(1500ms);
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
  EXPECT_EQ(log.find('\r'), std::string::npos) << log;
  EXPECT_EQ(log.rfind("work: 100% (", 0), 0u) << log;
}

TEST(ProgressTest, ShortWorkPrintsNothing) { EXPECT_EQ(StderrIntoAFile(0ms), ""); }

TEST(ProgressTest, OnATerminalUpdatesInPlace) {
  int master = -1, slave = -1;
  ASSERT_EQ(openpty(&master, &slave, nullptr, nullptr, nullptr), 0);
  WithStderrOn(slave, [] { Work(1800ms); });
  close(slave);
  std::string screen;
  char buffer[1024];
  for (ssize_t n; (n = read(master, buffer, sizeof buffer)) > 0;) screen.append(buffer, n);
  close(master);
  // At least one update before the final line, each begun with a carriage return.
  EXPECT_GE(std::count(screen.begin(), screen.end(), '\r'), 2) << screen;
  EXPECT_NE(screen.find("\rwork:  "), std::string::npos) << screen;
  EXPECT_NE(screen.find("\rwork: 100% ("), std::string::npos) << screen;
}

}  // namespace
}  // namespace rayset

#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace rayset {

// Progress of long work on stderr. On a terminal: "label: 42% (1.3 s)", rewritten in place at
// most every half second once the work has run for a second, and a final line. Into a file or
// a pipe (a log): only the final line, "label: 100% (12.3 s)", for work that ran a second or
// more. Thread-safe; silent unless enabled (the CLI enables it, tests and library users do not
// see it).
class Progress {
 public:
  Progress(std::string label, std::int64_t total);
  ~Progress();
  void Advance(std::int64_t done = 1);

  static void SetEnabled(bool enabled);

 private:
  void Print(bool final);

  std::string label_;
  std::int64_t total_;
  std::atomic<std::int64_t> done_{0};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
  bool printed_ = false;
  std::mutex mutex_;
};

}  // namespace rayset

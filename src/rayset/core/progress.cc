#include "rayset/core/progress.h"

#include <unistd.h>

#include <cstdio>

namespace rayset {
namespace {
std::atomic<bool> g_progress_enabled{false};

// Updates overwrite each other with carriage returns, which only a terminal shows as one line:
// in a log they would pile up on one line, so there only the final line is written.
bool StderrIsTerminal() { return isatty(STDERR_FILENO) == 1; }

// Work shorter than this prints nothing.
constexpr std::chrono::seconds kQuietStart{1};
}  // namespace

void Progress::SetEnabled(bool enabled) { g_progress_enabled = enabled; }

Progress::Progress(std::string label, std::int64_t total)
    : label_(std::move(label)),
      total_(total > 0 ? total : 1),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

Progress::~Progress() {
  if (printed_ || (g_progress_enabled && std::chrono::steady_clock::now() - start_ >= kQuietStart))
    Print(true);
}

void Progress::Advance(std::int64_t done) {
  done_ += done;
  if (!g_progress_enabled) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - start_ < kQuietStart) return;
  std::unique_lock lock(mutex_, std::try_to_lock);
  // last_print_ is read and written only under the lock (another thread may be printing).
  if (!lock.owns_lock() || now - last_print_ < std::chrono::milliseconds(500)) return;
  last_print_ = now;
  if (StderrIsTerminal()) Print(false);
}

void Progress::Print(bool final) {
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int percent = int(100 * std::min<std::int64_t>(done_, total_) / total_);
  std::fprintf(stderr, "%s%s: %3d%% (%.1f s)%s", StderrIsTerminal() ? "\r" : "", label_.c_str(),
               final ? 100 : percent, seconds, final ? "\n" : "");
  std::fflush(stderr);
  printed_ = true;
}

}  // namespace rayset

#include "rayset/core/io/atomic_file.h"

#include <unistd.h>

#include <array>
#include <atomic>
#include <climits>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "rayset/core/error.h"

namespace rayset {
namespace fs = std::filesystem;

namespace {

// The temporaries in progress, in fixed storage that a signal handler may read: a slot's path
// is written while only its owner holds it (`taken`), then published (`ready`).
struct Slot {
  std::atomic<bool> taken{false};
  std::atomic<bool> ready{false};
  char path[PATH_MAX];
};
std::array<Slot, 64> g_slots;
static_assert(std::atomic<bool>::is_always_lock_free);

// The slot now holding `path`, or -1 when none is free or the path does not fit (the file is
// then still written atomically, only not removed by a signal).
int Register(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;
  for (int i = 0; i < int(g_slots.size()); ++i) {
    bool expected = false;
    if (!g_slots[i].taken.compare_exchange_strong(expected, true)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].ready.store(true);
    return i;
  }
  return -1;
}

void Unregister(int slot) {
  if (slot < 0) return;
  g_slots[slot].ready.store(false);
  g_slots[slot].taken.store(false);
}

std::string TempPathFor(const std::string& path) {
  static std::atomic<long> counter{0};
  const fs::path target(path);
  const std::string name = fmt::format(".{}.partial-{}-{}{}", target.stem().string(), getpid(),
                                       counter++, target.extension().string());
  return (target.parent_path() / name).string();
}

}  // namespace

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temp_path_(TempPathFor(path_)), slot_(Register(temp_path_)) {}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  if (stream_.is_open()) stream_.close();
  std::error_code ignored;
  fs::remove(temp_path_, ignored);
  Unregister(slot_);
}

std::ofstream& AtomicFile::OpenStream() {
  stream_.open(temp_path_, std::ios::binary | std::ios::trunc);
  CheckInput(stream_.is_open(), "{}: cannot write", path_);
  return stream_;
}

void AtomicFile::Commit() {
  if (stream_.is_open()) {
    stream_.close();
    CheckInput(!stream_.fail(), "{}: write failed", path_);
  }
  std::error_code error;
  CheckInput(fs::is_regular_file(temp_path_, error), "{}: nothing was written", path_);
  fs::rename(temp_path_, path_, error);
  CheckInput(!error, "{}: cannot write ({})", path_, error.message());
  committed_ = true;
  Unregister(slot_);
}

void WriteFileAtomically(const std::string& path, const std::string& contents) {
  AtomicFile file(path);
  file.OpenStream().write(contents.data(), std::streamsize(contents.size()));
  file.Commit();
}

void RemoveFilesInProgress() {
  for (Slot& slot : g_slots)
    if (slot.ready.load()) unlink(slot.path);
}

}  // namespace rayset

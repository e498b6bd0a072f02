#pragma once

#include <fstream>
#include <string>

namespace rayset {

// An output file that is never seen half-written. It is written under a temporary name in the
// same folder as `path` (so that the rename stays on one file system) and renamed to `path` by
// Commit(), which is atomic: a reader, or a command killed at any moment, sees the old file or
// the whole new one. Without Commit() — an exception, an early return — the destructor removes
// the temporary. The temporary is hidden and keeps the extension, for writers that choose the
// format by it (cv::imwrite, cv::VideoWriter): DIR/.NAME.partial-PID-N.EXT.
//
//   AtomicFile file(path);
//   std::ofstream& out = file.OpenStream();  // or a writer of its own on file.temp_path()
//   out << ...;
//   file.Commit();
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_path_; }

  // Opens the temporary for writing (binary); throws InputError when it cannot be made.
  std::ofstream& OpenStream();
  // Closes the stream (if opened), checks that everything was written and renames the
  // temporary to path(); throws InputError naming path() otherwise.
  void Commit();

 private:
  std::string path_;
  std::string temp_path_;
  std::ofstream stream_;
  int slot_ = -1;  // in the table of temporaries that RemoveFilesInProgress removes
  bool committed_ = false;
};

// Writes `contents` (text or bytes) to `path` through an AtomicFile.
void WriteFileAtomically(const std::string& path, const std::string& contents);

// Removes the temporaries of every AtomicFile not yet committed or destroyed. Async-signal-safe:
// for a handler of SIGINT/SIGTERM (the CLI installs one), so that an interrupted command leaves
// none behind. (SIGKILL cannot be caught: it leaves the hidden temporary, never a truncated
// file under the output's name.)
void RemoveFilesInProgress();

}  // namespace rayset

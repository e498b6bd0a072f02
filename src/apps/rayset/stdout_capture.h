#pragma once

#include <string>

namespace rayset::cli {

// Redirects this process's standard output (file descriptor 1, so printf and std::cout alike)
// into a file while alive, and restores it on destruction; stderr (progress, errors) is left
// alone. The demo keeps what each stage printed beside its pictures.
class StdoutCapture {
 public:
  // Throws InputError when `path` cannot be opened.
  explicit StdoutCapture(const std::string& path);
  ~StdoutCapture();
  StdoutCapture(const StdoutCapture&) = delete;
  StdoutCapture& operator=(const StdoutCapture&) = delete;

 private:
  int saved_fd_ = -1;
};

}  // namespace rayset::cli

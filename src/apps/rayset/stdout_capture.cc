#include "apps/rayset/stdout_capture.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "rayset/core/error.h"

namespace rayset::cli {

StdoutCapture::StdoutCapture(const std::string& path) {
  std::fflush(stdout);
  std::cout.flush();
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  CheckInput(fd >= 0, "{}: cannot open for writing", path);
  saved_fd_ = ::dup(STDOUT_FILENO);
  ::dup2(fd, STDOUT_FILENO);
  ::close(fd);
}

StdoutCapture::~StdoutCapture() {
  std::fflush(stdout);
  std::cout.flush();
  ::dup2(saved_fd_, STDOUT_FILENO);
  ::close(saved_fd_);
}

}  // namespace rayset::cli

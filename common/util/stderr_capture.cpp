// SPDX-License-Identifier: Apache-2.0
#include "common/util/stderr_capture.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

namespace rvr {

StderrCapture::StderrCapture() {
  std::fflush(stderr);
  const std::string folder = std::filesystem::temp_directory_path().string();
  capture_ = ::open(folder.c_str(), O_TMPFILE | O_RDWR, 0600);
  if (capture_ < 0) return;  // then nothing is captured, and nothing lost
  saved_ = ::dup(2);
  if (saved_ < 0 || ::dup2(capture_, 2) < 0) {
    ::close(capture_);
    capture_ = -1;
  }
}

StderrCapture::~StderrCapture() {
  std::fflush(stderr);
  if (saved_ >= 0) {
    ::dup2(saved_, 2);
    ::close(saved_);
  }
  if (capture_ >= 0) ::close(capture_);
}

std::string StderrCapture::text() const {
  std::string out;
  if (capture_ < 0) return out;
  std::fflush(stderr);
  char buffer[4096];
  ssize_t n;
  off_t at = 0;
  while ((n = ::pread(capture_, buffer, sizeof buffer, at)) > 0) {
    out.append(buffer, size_t(n));
    at += n;
  }
  return out;
}

}  // namespace rvr

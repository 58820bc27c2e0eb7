// SPDX-License-Identifier: Apache-2.0
#pragma once
// Holds what a library writes to the process's stderr (file descriptor 2) while an object of
// this class lives, for libraries that print their own line before returning an error
// (libpng prints "libpng error: ..." through OpenImageIO): our one-line message is the error,
// and their line would be a second, unasked-for one. Not for threaded sections: the
// redirection is process-wide.
#include <string>

namespace rvr {

class StderrCapture {
 public:
  StderrCapture();
  ~StderrCapture();  // restores stderr
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;
  std::string text() const;  // what was written so far

 private:
  int saved_ = -1;    // the original stderr
  int capture_ = -1;  // an unnamed temporary file
};

}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
#pragma once
// A tiny tmpfs on a fresh folder, for writing into a full filesystem. Mounting needs root (or
// CAP_SYS_ADMIN): where it cannot mount, mounted() is false and reason() says why, for
// GTEST_SKIP().
#include <cstddef>
#include <string>

#include "tests/common/temp_files.h"

namespace rvr::testing {

class SmallFilesystem {
 public:
  explicit SmallFilesystem(size_t bytes = 64 * 1024);
  ~SmallFilesystem();  // unmounts
  SmallFilesystem(const SmallFilesystem&) = delete;
  SmallFilesystem& operator=(const SmallFilesystem&) = delete;

  bool mounted() const { return mounted_; }
  const std::string& reason() const { return reason_; }
  const TempFolder& folder() const { return folder_; }  // the mount point
  std::string path(const std::string& name) const { return folder_.path(name); }

 private:
  TempFolder folder_;
  bool mounted_ = false;
  std::string reason_;
};

}  // namespace rvr::testing

// SPDX-License-Identifier: Apache-2.0
#include "tests/common/small_filesystem.h"

#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace rvr::testing {

SmallFilesystem::SmallFilesystem(size_t bytes) {
  if (::geteuid() != 0) {
    reason_ = "mounting a small tmpfs needs root";
    return;
  }
  const std::string options = "size=" + std::to_string(bytes);
  if (::mount("tmpfs", folder_.path("").c_str(), "tmpfs", 0, options.c_str()) != 0) {
    reason_ = std::string("cannot mount a small tmpfs: ") + std::strerror(errno);
    return;
  }
  mounted_ = true;
}

SmallFilesystem::~SmallFilesystem() {
  // Detached, so that a file a failed test left open does not keep it mounted.
  if (mounted_) ::umount2(folder_.path("").c_str(), MNT_DETACH);
}

}  // namespace rvr::testing

// SPDX-License-Identifier: Apache-2.0
#include "app/cli/version.h"

// Written into the build folder by cmake/build_version.cmake: RVR_VERSION, RVR_GIT_DESCRIBE.
#include "rvr_build_version.h"

namespace rvr {

std::string_view rvr_version() { return RVR_VERSION; }

std::string_view rvr_git_describe() { return RVR_GIT_DESCRIBE; }

std::string version_line() {
  return "rvr " + std::string(rvr_version()) + " (git " + std::string(rvr_git_describe()) + ")";
}

}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
#pragma once
// Which rvr this is: what `rvr --version` prints, and what every JSON document rvr writes
// names as its writer (app/cli/json_document.h).
#include <string>
#include <string_view>

namespace rvr {

// The project's version, project(VERSION) in the top CMakeLists.txt: "0.1.0".
std::string_view rvr_version();
// `git describe --always --dirty` of the source tree this binary was built from, taken at
// build time ("8ce1071", "v0.1.0-3-g8ce1071-dirty"), or "unknown" for a tree outside git.
std::string_view rvr_git_describe();
// "rvr 0.1.0 (git 8ce1071-dirty)", the line `rvr --version` prints.
std::string version_line();

}  // namespace rvr

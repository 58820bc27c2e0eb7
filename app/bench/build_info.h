// SPDX-License-Identifier: Apache-2.0
#pragma once
// The build that ran a sweep, for the results' context: compiler and flags, build type, the
// source tree's `git describe --always --dirty` (app/cli/version.h), and the versions of Embree,
// TBB and OpenImageIO as their headers' version macros said when this was compiled. Mesa's version
// is not in a header: gl:llvmpipe's runs report it (GL_VERSION), and `rvr bench` adds it from them.
#include <nlohmann/json.hpp>
#include <string>

namespace rvr {

// {"compiler", "flags", "cmake_build_type", "git_describe", "libraries": {"embree", "tbb",
//  "openimageio"}}.
nlohmann::json build_json();

// "4.5 (Compatibility Profile) Mesa 22.3.6" -> "22.3.6"; "" where the text names no Mesa.
std::string mesa_version_of(const std::string& gl_version);

}  // namespace rvr

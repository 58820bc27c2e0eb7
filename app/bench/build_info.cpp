// SPDX-License-Identifier: Apache-2.0
#include "app/bench/build_info.h"

#include <OpenImageIO/oiioversion.h>
#include <embree3/rtcore_config.h>
#include <oneapi/tbb/version.h>

#include "app/bench/build_values.h"  // made by CMake from build_values.h.in
#include "app/cli/version.h"

namespace rvr {

nlohmann::json build_json() {
  return {{"compiler", kBuildCompiler},
          {"flags", kBuildFlags},
          {"cmake_build_type", kBuildType},
          {"git_describe", std::string(rvr_git_describe())},
          {"libraries",
           {{"embree", RTC_VERSION_STRING},
            {"tbb", TBB_VERSION_STRING},
            {"openimageio", OIIO_VERSION_STRING}}}};
}

std::string mesa_version_of(const std::string& gl_version) {
  const std::string key = "Mesa ";
  const size_t at = gl_version.find(key);
  if (at == std::string::npos) return "";
  const size_t start = at + key.size();
  const size_t end = gl_version.find_first_of(" )", start);
  return gl_version.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

}  // namespace rvr

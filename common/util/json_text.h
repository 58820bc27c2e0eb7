// SPDX-License-Identifier: Apache-2.0
#pragma once
// A JSON file parsed strictly, for scene, sweep and results files: a syntax error, a number
// too large for a double ("fov": 1e999) or a key given twice in one object is an InputError
// naming the file and line (nlohmann::json would keep the last of two keys, silently). A path
// that is a directory, or cannot be read, is an InputError naming it and `expected`, what the
// file should have been ("a scene file").
#include <nlohmann/json.hpp>
#include <string>

namespace rvr {

nlohmann::json parse_json_file(const std::string& path, const std::string& expected);

}  // namespace rvr

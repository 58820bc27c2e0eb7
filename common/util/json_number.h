// SPDX-License-Identifier: Apache-2.0
#pragma once
// A number in a JSON document rvr writes. JSON has no infinity and no NaN (a reader may choke
// on the Infinity some writers print, and nlohmann::json would write a bare null), so such a
// value is written as null beside a field KEY_is that says which it was:
//
//     "hardfail": null, "hardfail_is": "inf"        (no limit)
//
// A finite value is written as itself, with no KEY_is. docs/schemas/ describe both forms.
#include <nlohmann/json.hpp>
#include <string>

namespace rvr {

// object[key] = value, or null and object[key + "_is"] = "inf", "-inf" or "nan".
void put_number(nlohmann::json& object, const std::string& key, double value);

}  // namespace rvr

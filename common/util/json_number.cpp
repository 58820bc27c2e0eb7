// SPDX-License-Identifier: Apache-2.0
#include "common/util/json_number.h"

#include <cmath>

namespace rvr {

void put_number(nlohmann::json& object, const std::string& key, double value) {
  if (std::isfinite(value)) {
    object[key] = value;
    object.erase(key + "_is");
    return;
  }
  object[key] = nullptr;
  object[key + "_is"] = std::isnan(value) ? "nan" : value > 0.0 ? "inf" : "-inf";
}

}  // namespace rvr

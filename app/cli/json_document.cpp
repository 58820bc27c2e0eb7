// SPDX-License-Identifier: Apache-2.0
#include "app/cli/json_document.h"

#include <string>

#include "app/cli/version.h"

namespace rvr {

void add_document_header(nlohmann::json& document, int schema_version) {
  document["rvr_version"] = std::string(rvr_version());
  document["rvr_git_describe"] = std::string(rvr_git_describe());
  document["schema_version"] = schema_version;
}

}  // namespace rvr

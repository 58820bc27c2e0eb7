// SPDX-License-Identifier: Apache-2.0
#include "common/scene/load_warnings.h"

#include "common/util/error.h"

namespace rvr {

void LoadWarnings::add(std::string_view file, int line, std::string_view message) {
  if (options_.strict)
    throw_input_error(file, line, std::string(message) + " (an error under --strict)");
  messages_.push_back(located_message(file, line, message));
}

}  // namespace rvr

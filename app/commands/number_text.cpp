// SPDX-License-Identifier: Apache-2.0
#include "app/commands/number_text.h"

#include <iomanip>
#include <sstream>

namespace rvr {

std::string megabytes(int64_t bytes) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << double(bytes) / (1024.0 * 1024.0) << " MiB";
  return s.str();
}

std::string milliseconds(double seconds) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << seconds * 1e3 << " ms";
  return s.str();
}

}  // namespace rvr

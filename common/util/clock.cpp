// SPDX-License-Identifier: Apache-2.0
#include "common/util/clock.h"

#include <chrono>

namespace rvr {

int64_t monotonic_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace rvr

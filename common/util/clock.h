// SPDX-License-Identifier: Apache-2.0
#pragma once
// The one clock every timing reads: std::chrono::steady_clock, in nanoseconds.
#include <cstdint>

namespace rvr {

int64_t monotonic_ns();

}  // namespace rvr

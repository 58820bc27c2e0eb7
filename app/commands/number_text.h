// SPDX-License-Identifier: Apache-2.0
#pragma once
// Sizes and times as the subcommands print them, in their logs and reports.
#include <cstdint>
#include <string>

namespace rvr {

std::string megabytes(int64_t bytes);      // "18.8 MiB"
std::string milliseconds(double seconds);  // "5.66 ms"

}  // namespace rvr

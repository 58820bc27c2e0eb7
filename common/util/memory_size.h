// SPDX-License-Identifier: Apache-2.0
#pragma once
// Sizes of memory as a user types and reads them, and how much this machine has.
#include <cstdint>
#include <string>
#include <string_view>

namespace rvr {

// What the machine gives this process: physical memory, or the cgroup's limit when lower.
uint64_t available_memory_bytes();
// The budget when none is given: 80% of available_memory_bytes().
uint64_t default_memory_budget();

// "4G", "512M", "1.5GiB", "64k", "1048576" (bytes) -> bytes; units are binary (1K = 1024).
// Throws InputError naming the text.
uint64_t parse_memory_size(std::string_view text);
// "18.4 GiB", "512.0 MiB", "900 bytes": how messages show a size.
std::string memory_size_text(uint64_t bytes);

}  // namespace rvr

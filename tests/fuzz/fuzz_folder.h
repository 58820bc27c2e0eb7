// SPDX-License-Identifier: Apache-2.0
#pragma once
// A folder of this fuzzing process's own, for harnesses whose code under test reads files:
// each input is written to a fixed name in it, overwriting the last.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace rvr::fuzz {

// The folder (made once, under $TMPDIR or /tmp, removed when the process exits).
const std::string& fuzz_folder();

// Writes `bytes` to fuzz_folder()/name and returns that path.
std::string write_fuzz_file(std::string_view name, std::string_view bytes);

inline std::string_view as_text(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace rvr::fuzz

// SPDX-License-Identifier: Apache-2.0
#include "common/util/memory_size.h"

#include <unistd.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <optional>
#include <sstream>

#include "common/util/error.h"

namespace rvr {

namespace {

// cgroup v2's memory.max: a number of bytes, or "max" for none.
std::optional<uint64_t> cgroup_memory_limit() {
  std::ifstream in("/sys/fs/cgroup/memory.max");
  uint64_t bytes = 0;
  if (in >> bytes && bytes > 0) return bytes;
  return std::nullopt;
}

}  // namespace

uint64_t available_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page_size = sysconf(_SC_PAGE_SIZE);
  uint64_t bytes = pages > 0 && page_size > 0 ? uint64_t(pages) * uint64_t(page_size) : 0;
  if (const auto limit = cgroup_memory_limit(); limit && (bytes == 0 || *limit < bytes))
    bytes = *limit;
  return bytes;
}

uint64_t default_memory_budget() { return available_memory_bytes() / 5 * 4; }

uint64_t parse_memory_size(std::string_view text) {
  auto fail = [&]() -> uint64_t {
    throw_input_error("--max-memory: expected a size such as 4G, 512M or 1048576 (bytes), got '" +
                      std::string(text) + "'");
  };
  double number = 0.0;
  const char* end = text.data() + text.size();
  const auto [rest, ec] = std::from_chars(text.data(), end, number);
  if (ec != std::errc() || !(number > 0.0)) return fail();
  std::string unit(rest, end);
  for (char& c : unit) c = char(std::toupper(static_cast<unsigned char>(c)));
  if (unit.ends_with("IB"))
    unit.resize(unit.size() - 2);
  else if (unit.size() == 2 && unit.back() == 'B')
    unit.resize(1);
  int shift = 0;
  if (unit.empty() || unit == "B")
    shift = 0;
  else if (unit == "K")
    shift = 10;
  else if (unit == "M")
    shift = 20;
  else if (unit == "G")
    shift = 30;
  else if (unit == "T")
    shift = 40;
  else
    return fail();
  const double bytes = std::ldexp(number, shift);
  if (!(bytes >= 1.0 && bytes < 0x1p63)) return fail();
  return uint64_t(bytes);
}

std::string memory_size_text(uint64_t bytes) {
  static const char* const kUnits[] = {"KiB", "MiB", "GiB", "TiB"};
  if (bytes < 1024) return std::to_string(bytes) + " bytes";
  double value = double(bytes) / 1024.0;
  int unit = 0;
  while (value >= 1024.0 && unit < 3) {
    value /= 1024.0;
    ++unit;
  }
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << value << " " << kUnits[unit];
  return out.str();
}

}  // namespace rvr

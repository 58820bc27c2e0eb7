// SPDX-License-Identifier: Apache-2.0
#include "app/cli/value_checks.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

#include "common/image/image_file.h"
#include "common/util/error.h"

namespace rvr {

namespace {

// The whole of `text` as a double; false when it is not one number.
bool read_number(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && !std::isspace(static_cast<unsigned char>(text[0]));
}

}  // namespace

CLI::Validator number_up_to(double most) {
  std::ostringstream limit;
  limit << most;
  const std::string range = std::isinf(most) ? "NUMBER >= 0" : "NUMBER in [0, " + limit.str() + "]";
  return CLI::Validator(
      [most, range](std::string& text) -> std::string {
        double v = 0.0;
        if (!read_number(text, v) || !(v >= 0.0 && v <= most))
          return "expected a " + range + ", got '" + text + "'";
        return {};
      },
      range);
}

CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        if (!read_number(text, v) || !std::isfinite(v) || !(v > 0.0))
          return "expected a finite number > 0, got '" + text + "'";
        return {};
      },
      "NUMBER > 0");
}

CLI::Validator whole_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text.empty() ||
            !std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); }))
          return "expected a whole number >= 0, got '" + text + "'";
        return {};
      },
      "N >= 0");
}

CLI::Validator whole_number_in(int64_t least, int64_t most) {
  const std::string range = std::to_string(least) + " to " + std::to_string(most);
  return CLI::Validator(
      [least, most, range](std::string& text) -> std::string {
        int64_t v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (text.empty() || ec != std::errc() || end != text.data() + text.size() || v < least ||
            v > most)
          return "expected a whole number " + range + ", got '" + text + "'";
        return {};
      },
      "N in " + range);
}

CLI::Validator image_file_name() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          check_image_format(text);
        } catch (const InputError& e) {
          return e.what();
        }
        return {};
      },
      "FILE");
}

}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
#include "common/util/error.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace rvr {

std::string located_message(std::string_view file, int line, std::string_view message) {
  std::string text(file);
  if (!file.empty()) {
    if (line > 0) text.append(":").append(std::to_string(line));
    text.append(": ");
  }
  return text.append(message);
}

void throw_input_error(std::string_view file, int line, std::string_view message) {
  throw InputError(located_message(file, line, message));
}

void throw_input_error(std::string_view message) { throw_input_error({}, 0, message); }

std::string number_text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

std::string float_text(float value) {
  std::string text = number_text(value);
  if (std::strtof(text.c_str(), nullptr) == value || !std::isfinite(value)) return text;
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace rvr

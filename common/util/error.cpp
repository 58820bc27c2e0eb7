#include "common/util/error.h"

#include <cstdio>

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

}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a loader drops or works around while still loading (a missing texture, a `usemtl`
// with no material library), said as a warning instead of failing the load. Warnings are
// "file:line: message", like errors; under `strict` (`--strict` on the command line) the
// first one is thrown as an InputError instead, for users who want every quirk refused.
#include <string>
#include <string_view>
#include <vector>

namespace rvr {

struct LoadOptions {
  bool strict = false;  // every warning is an error
};

class LoadWarnings {
 public:
  explicit LoadWarnings(const LoadOptions& options = {}) : strict_(options.strict) {}
  // Records the warning, or throws it as an InputError when strict.
  void add(std::string_view file, int line, std::string_view message);
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  bool strict_;
  std::vector<std::string> messages_;
};

}  // namespace rvr

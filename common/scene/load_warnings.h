// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a loader drops or works around while still loading (a missing texture, a `usemtl`
// with no material library), said as a warning instead of failing the load. Warnings are
// "file:line: message", like errors; under `strict` (`--strict` on the command line) the
// first one is thrown as an InputError instead, for users who want every quirk refused.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rvr {

struct LoadOptions {
  bool strict = false;  // every warning is an error
  // A scene or model file larger than this is refused before it is read (0: any size), and
  // `max_file_why` names the limit in the message ("the memory budget of 1.0 GiB
  // (--max-memory)"): common/scene/file_size_limit.h.
  uint64_t max_file_bytes = 0;
  std::string max_file_why = {};
};

class LoadWarnings {
 public:
  explicit LoadWarnings(LoadOptions options = {}) : options_(std::move(options)) {}
  // What the load was asked for (the loaders read the file-size limit from it).
  const LoadOptions& options() const { return options_; }
  // Records the warning, or throws it as an InputError when strict.
  void add(std::string_view file, int line, std::string_view message);
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  LoadOptions options_;
  std::vector<std::string> messages_;
};

}  // namespace rvr

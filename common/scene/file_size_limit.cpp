// SPDX-License-Identifier: Apache-2.0
#include "common/scene/file_size_limit.h"

#include <filesystem>
#include <system_error>

#include "common/util/error.h"
#include "common/util/memory_size.h"

namespace rvr {

void check_file_size(const std::string& path, const LoadOptions& options) {
  if (options.max_file_bytes == 0) return;
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size <= options.max_file_bytes) return;
  throw_input_error(path, 0,
                    "the file is " + memory_size_text(uint64_t(size)) + ", more than " +
                        (options.max_file_why.empty() ? memory_size_text(options.max_file_bytes)
                                                      : options.max_file_why) +
                        ": reading it would hold at least as much");
}

}  // namespace rvr

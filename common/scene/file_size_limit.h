// SPDX-License-Identifier: Apache-2.0
#pragma once
// The memory budget applied to reading: a scene or model file is read, and its text checked,
// as it streams by, but the mesh it builds grows with it (and a UTF-16 file is decoded whole),
// so a file larger than LoadOptions::max_file_bytes is refused by its size alone, before a
// byte of it is read.
#include <string>

#include "common/scene/load_warnings.h"

namespace rvr {

// Throws InputError naming the file, its size and the limit (options.max_file_why) when the
// file at `path` is larger than options.max_file_bytes (0: no limit). A file whose size cannot
// be read is left to the reader, which names what is wrong with it.
void check_file_size(const std::string& path, const LoadOptions& options);

}  // namespace rvr

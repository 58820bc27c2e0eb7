// SPDX-License-Identifier: Apache-2.0
#pragma once
// Files an OBJ or MTL names (mtllib, map_Kd), found the way exporters write them: relative
// to the naming file's folder, with Windows separators ("textures\wood.png") and in another
// case than on disk ("Wood.PNG" for wood.png), as files made on Windows and macOS are.
#include <filesystem>
#include <optional>
#include <string>

namespace rvr {

// The existing file `name` refers to, relative to `folder` unless absolute: the exact path
// first, then with '\' read as '/', then each component matched without regard to case (the
// first match in sorted order, so the answer does not depend on the directory's order).
std::optional<std::filesystem::path> find_model_file(const std::filesystem::path& folder,
                                                     const std::string& name);

// A path written on another machine ("C:\Users\me\wood.png", "/home/me/wood.png") that is
// not here: its file name alone, found beside the naming file as Blender's importer and
// others do; nullopt for a relative name or one that is not found there either.
std::optional<std::filesystem::path> find_foreign_model_file(const std::filesystem::path& folder,
                                                             const std::string& name);

}  // namespace rvr

#pragma once
// A strict line-by-line check of an OBJ file's v, vn, vt and f statements, before
// tinyobjloader reads it: tinyobjloader reads "v 1 abc 2" as a zero and skips what it cannot
// parse, which would give a silently wrong mesh. This names the file and line instead.
#include <string>

namespace rvr {

// Throws InputError for a missing file, a malformed or non-finite number, a face with fewer
// than three vertices, or an index out of range. Also refuses coordinates beyond
// kMaxCoordinate (see scene.h).
void validate_obj_text(const std::string& path);

}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
#pragma once
// OBJ files, loaded whole or streamed (see scene_loader.h for the scene-level entry points).
#include <memory>
#include <string>

#include "common/scene/load_warnings.h"
#include "common/scene/scene.h"
#include "common/scene/triangle_stream.h"

namespace rvr {

// Throws InputError unless `path` is an existing regular file named *.obj.
void check_obj_path(const std::string& path);

// Appends the OBJ's triangles, vertices and materials to `scene`; what it drops (a missing
// texture, a `usemtl` with no material library, lines and points) goes to `warnings`.
void load_obj(const std::string& path, Scene& scene, LoadWarnings& warnings);

// Reads the OBJ's materials (into `environment`) and positions and returns a stream of its
// triangles, which holds only the positions.
std::unique_ptr<TriangleStream> open_obj_stream(const std::string& path, Scene& environment,
                                                LoadWarnings& warnings);

}  // namespace rvr

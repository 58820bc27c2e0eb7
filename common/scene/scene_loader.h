// SPDX-License-Identifier: Apache-2.0
#pragma once
// Scene loading: anything a user can name as a scene.
//   path/to/model.obj       an OBJ (+ its MTL); an automatic camera frames it, with a headlight
//   path/to/scene.json      meshes with transforms, camera, lights, shading (docs/scene-format.md)
//   gen:NAME?key=value&...  a procedural scene (common/scene/generators.h)
// Every failure throws InputError naming the file, line or value; what loading drops or works
// around (a missing texture, say) is in Scene::warnings, or an error under options.strict.
#include <memory>
#include <string>
#include <string_view>

#include "common/scene/load_warnings.h"
#include "common/scene/scene.h"
#include "common/scene/triangle_stream.h"

namespace rvr {

Scene load_scene(const std::string& source, const LoadOptions& options = {});

// A JSON scene file (docs/scene-format.md).
Scene load_json_scene(const std::string& path, LoadWarnings& warnings);

// A scene without its mesh (camera, lights, materials, background) plus a stream of its
// triangles, for renderers that never hold the mesh. Works for gen: scenes and OBJ files.
struct StreamedScene {
  Scene environment;  // mesh empty; its bounds in environment.streamed_bounds
  std::unique_ptr<TriangleStream> triangles;
};
StreamedScene open_scene_stream(const std::string& source, const LoadOptions& options = {});

// The automatic camera for a scene with no camera of its own (frame_bounds), checked now so
// that a scene it cannot frame is refused naming the scene and why: all its vertices at one
// point, or coordinates so large that the camera would stand beyond the supported range.
CameraParams frame_scene(const Bounds& bounds, const std::string& source);

}  // namespace rvr

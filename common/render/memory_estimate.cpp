// SPDX-License-Identifier: Apache-2.0
#include "common/render/memory_estimate.h"

#include "common/frame/frame.h"
#include "common/render/renderer.h"
#include "common/scene/scene.h"

namespace rvr {

namespace {

// The bytes of one element of a mesh's or a frame's array, from the array's own type.
template <class Array>
constexpr uint64_t kElementBytes = sizeof(typename Array::value_type);

}  // namespace

uint64_t mesh_bytes(uint64_t triangles, uint64_t vertices) {
  using Mesh = TriangleMesh;
  return vertices *
         (kElementBytes<decltype(Mesh::positions)> + kElementBytes<decltype(Mesh::normals)> +
          kElementBytes<decltype(Mesh::uvs)>)+triangles *
         (kElementBytes<decltype(Mesh::indices)> + kElementBytes<decltype(Mesh::materials)>);
}

EstimatedScene in_memory_scene(const SceneSize& size) { return {size}; }

EstimatedScene loaded_scene(const Scene& scene) {
  return {{scene.mesh.triangle_count(), scene.mesh.vertex_count()}, &scene};
}

EstimatedScene streamed_scene(uint64_t triangles, uint64_t stream_bytes) {
  return {{triangles, 0}, nullptr, true, stream_bytes};
}

uint64_t scene_geometry_bytes(const EstimatedScene& scene) {
  if (scene.streamed) return scene.stream_bytes;
  if (scene.loaded) return scene.loaded->mesh.bytes();
  return mesh_bytes(scene.size.triangles, scene.size.vertices);
}

uint64_t render_samples(const RenderSettings& settings) {
  return uint64_t(settings.width) * uint64_t(settings.height) * uint64_t(settings.spp);
}

uint64_t frame_bytes(int width, int height, int spp, bool with_cost) {
  const uint64_t per_sample = kElementBytes<decltype(Frame::color)> +
                              kElementBytes<decltype(Frame::depth)> +
                              kElementBytes<decltype(Frame::triangle)> +
                              (with_cost ? kElementBytes<decltype(Frame::cost)> : 0);
  return uint64_t(width) * uint64_t(height) * uint64_t(spp) * per_sample;
}

uint64_t frame_bytes(const RenderSettings& settings) {
  return frame_bytes(settings.width, settings.height, settings.spp, settings.collect_cost);
}

MemoryEstimate mesh_and_frame_estimate(const EstimatedScene& scene,
                                       const RenderSettings& settings) {
  MemoryEstimate e;
  e.scene_bytes = scene_geometry_bytes(scene);
  e.framebuffer_bytes = frame_bytes(settings);
  return e;
}

}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a renderer expects to hold for a render, before it runs (what `rvr info` prints and
// --max-memory checks, common/render/memory_budget.h), and the byte formulas every renderer's
// estimate is built from: the mesh as common/ holds it, the Frame as the ledger books it, and
// the samples a per-sample buffer holds. A renderer adds only what is its own (a BVH's size
// rule, a grid's cells, bins, GL's attachments), so that the shared parts cannot drift apart.
#include <cstdint>

#include "common/scene/scene_size.h"

namespace rvr {

struct RenderSettings;  // common/render/renderer.h
struct Scene;           // common/scene/scene.h

// What an estimate knows of the scene it is made for.
struct EstimatedScene {
  SceneSize size;
  // The scene itself once loaded; null before (a generator checked from its name) and for a
  // stream. What depends on the geometry and not only on the counts (a grid's references, the
  // arrays' capacities, textures) is counted from it when it is there.
  const Scene* loaded = nullptr;
  // The triangles stream by (rvr render --stream): no mesh is held, only what the stream
  // keeps itself (`stream_bytes`: an OBJ's positions; a generator keeps nothing) and the
  // renderer's batches of streamed triangles.
  bool streamed = false;
  uint64_t stream_bytes = 0;
};
// A scene of that size in memory, not loaded yet.
EstimatedScene in_memory_scene(const SceneSize& size);
// A loaded scene.
EstimatedScene loaded_scene(const Scene& scene);
// A stream of `triangles` (0: not known) that holds `stream_bytes` itself.
EstimatedScene streamed_scene(uint64_t triangles, uint64_t stream_bytes = 0);

// By the ledger's categories: scene geometry; acceleration structures; framebuffers; and
// scratch, what a render holds only while it runs (bins, set-up triangles, projected
// vertices, a stream's batch), the ledger's Bins and Scratch.
struct MemoryEstimate {
  uint64_t scene_bytes = 0;         // geometry the renderer keeps
  uint64_t acceleration_bytes = 0;  // BVH, grid
  uint64_t framebuffer_bytes = 0;
  uint64_t scratch_bytes = 0;  // bins, setups, batches
  uint64_t total() const {
    return scene_bytes + acceleration_bytes + framebuffer_bytes + scratch_bytes;
  }
};

// The mesh arrays every renderer reads: positions, normals, uvs per vertex; the index triple
// and the material per triangle.
uint64_t mesh_bytes(uint64_t triangles, uint64_t vertices);
// The scene geometry a render holds, as the ledger books it: the mesh's arrays (their capacity,
// when it is loaded), or a stream's own bytes.
uint64_t scene_geometry_bytes(const EstimatedScene& scene);

// The samples of a render: width x height x spp.
uint64_t render_samples(const RenderSettings& settings);

// A Frame's bytes (Frame::bytes(), which the ledger books): colour, depth and triangle id per
// sample, and the cost when it is collected.
uint64_t frame_bytes(int width, int height, int spp, bool with_cost);
// The frame the settings ask for.
uint64_t frame_bytes(const RenderSettings& settings);

// The scene geometry and the frame, nothing else: what every renderer holds at the least, and
// Renderer::estimate_memory's default.
MemoryEstimate mesh_and_frame_estimate(const EstimatedScene& scene, const RenderSettings& settings);

}  // namespace rvr

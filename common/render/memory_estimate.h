// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a renderer expects to hold for a render, before it runs (what `rvr info` prints and
// --max-memory checks, common/render/memory_budget.h), and the byte formulas every renderer's
// estimate is built from: the mesh as common/ holds it, the Frame as the ledger books it, and
// the samples a per-sample buffer holds. A renderer adds only what is its own (a BVH's size
// rule, a grid's cells, bins, GL's attachments), so that the shared parts cannot drift apart.
#include <cstdint>

namespace rvr {

struct RenderSettings;  // common/render/renderer.h

struct MemoryEstimate {
  uint64_t scene_bytes = 0;         // geometry the renderer keeps
  uint64_t acceleration_bytes = 0;  // BVH, grid, bins
  uint64_t framebuffer_bytes = 0;
  uint64_t total() const { return scene_bytes + acceleration_bytes + framebuffer_bytes; }
};

// The mesh arrays every renderer reads: positions, normals, uvs per vertex; the index triple
// and the material per triangle.
uint64_t mesh_bytes(uint64_t triangles, uint64_t vertices);

// The samples of a render: width x height x spp.
uint64_t render_samples(const RenderSettings& settings);

// A Frame's bytes (Frame::bytes(), which the ledger books): colour, depth and triangle id per
// sample, and the cost when it is collected.
uint64_t frame_bytes(int width, int height, int spp, bool with_cost);
// The frame the settings ask for.
uint64_t frame_bytes(const RenderSettings& settings);

// The mesh and the frame, nothing else: what every renderer holds at the least, and
// Renderer::estimate_memory's default.
MemoryEstimate mesh_and_frame_estimate(uint64_t triangles, uint64_t vertices,
                                       const RenderSettings& settings);

}  // namespace rvr

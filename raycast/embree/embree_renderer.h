// SPDX-License-Identifier: Apache-2.0
#pragma once
// raycast:embree: the same pixels-then-triangles loop, with Embree's BVH in place of "every
// triangle" and with rays traced in groups.
//
//   frame:  tiles of 16x16 pixels in parallel (common/util/parallel.h)
//   tile:   skipped when it lies outside the scene's projected bounding box (all its rays would
//           miss: the box test at the BVH's root, done once per tile instead of per ray);
//           else its 256 x spp samples in a fixed slot order (4x4-pixel blocks, sample by
//           sample): pass 1 traces them all, pass 2 the shadow rays, pass 3 shades them into
//           the tile's image in cache, which goes to the frame row by row with non-temporal
//           stores (common/util/streaming_copy.h), misses included
//   trace:  by mode (options["mode"], EmbreeMode below): packets of the device's native width
//           (the default), packets of 4, 8 or 16, a stream over the tile, or single rays;
//           bench/raycast/README.md says what each costs
//   shuffled: the one mode without tiles: single rays over the whole frame in a fixed, seeded
//           permutation of its pixels, 256 pixels to a worker's batch, each sample stored
//           straight into the frame; the same image as every other mode, traced with no
//           coherence between one ray and the next (bench/coherence/README.md)
//
// options["quality"] = low | medium (default) | high: the BVH build quality.
// The BVH is built and timed as Phase::Build; tracing and shading as Phase::Render.
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/render/renderer.h"
#include "common/shading/shading.h"
#include "common/view/camera.h"
#include "raycast/embree/camera_rays.h"
#include "raycast/embree/embree_scene.h"

namespace rvr::raycast {

// The trace modes. Their one list is the table in trace_modes.cpp: option mode's values
// (parse_embree_mode), the help text's list (embree_mode_names), the benchmark's modes
// (embree_modes) and the dispatch to each mode's passes all read it.
enum class EmbreeMode {
  Packet,    // the widest packet the device runs natively: EmbreeFrameJob resolves it
  Packet4,   // rtcIntersect4 / rtcOccluded4: a packet is a 4x1 row of a 4x4-pixel block
  Packet8,   // rtcIntersect8 / rtcOccluded8: half a block, 4x2
  Packet16,  // rtcIntersect16 / rtcOccluded16: one block
  Stream,    // rtcIntersect1M / rtcOccluded1M over the tile, RTC_INTERSECT_CONTEXT_FLAG_COHERENT
  Single,    // rtcIntersect1 / rtcOccluded1 per ray
  Shuffled,  // the same single rays, in a shuffled pixel order over the frame (no tiles)
};
inline constexpr EmbreeMode kDefaultEmbreeMode = EmbreeMode::Packet;

std::string_view to_string(EmbreeMode mode);
// Option mode's value -> the mode; throws InputError naming the value and the choices.
EmbreeMode parse_embree_mode(std::string_view name);
// The option's values, in the table's order, joined by `separator`.
std::string embree_mode_names(std::string_view separator);
// Every mode of the table, in its order, Packet included.
std::vector<EmbreeMode> embree_modes();

// Everything a frame needs that does not change from frame to frame: prepared once, so that a
// benchmark can render it repeatedly.
struct EmbreeFrameJob {
  EmbreeFrameJob(const EmbreeScene& accel, const Scene& scene, const RenderSettings& settings,
                 EmbreeMode mode);
  const EmbreeScene& accel;
  const Scene& scene;
  Camera camera;
  ShadingContext shading;
  std::span<const glm::ivec2> pattern;
  SampleDirections directions;  // the packets' ray directions, by table (camera_rays.h)
  EmbreeMode mode;              // resolved: never Packet
  // Shuffled mode: every pixel (y * width + x) once, in the seeded order it is traced in;
  // empty in the other modes.
  std::vector<uint32_t> pixel_order;
  bool shadows;
  float shadow_offset;
  int threads;  // resolved: >= 1
  // The pixels [x0, x1) x [y0, y1) the BVH's bounding box can cover on screen (its projected
  // corners, plus a margin); a tile outside it misses everything and casts no rays. The whole
  // image when a corner lies behind the eye.
  glm::ivec4 covered;
  RenderProgress* progress;  // the settings': counts the tiles done, when not null
};

// Traces, shades and stores every sample of `frame` (sized for the job's size and spp; misses
// are written too, so it needs no clearing); adds rays, shadow rays, shaded samples to stats.
void render_embree_frame(const EmbreeFrameJob& job, Frame& frame, Stats& stats);

// render_embree_frame's frame without shading: the same depths and triangle ids, the same
// tile images copied out the same way, but every hit white and no shadow rays; the benchmark's
// middle step between the bare loop and the full frame (what writing the frame costs).
void store_embree_frame(const EmbreeFrameJob& job, Frame& frame);

// The bare loop: the same camera rays through the same tiles and the same trace calls, with no
// shading and nothing stored. Returns how many samples hit something.
uint64_t trace_embree_frame(const EmbreeFrameJob& job);

}  // namespace rvr::raycast

// SPDX-License-Identifier: Apache-2.0
#pragma once
// raycast:embree's trace modes (EmbreeMode, embree_renderer.h) as the tile driver calls them:
// pass 1, a tile's camera rays into hits, and pass 2, the hits' shadow rays into visibility,
// each dispatched once per tile through the modes' table (trace_modes.cpp). The camera rays'
// staging for the one-by-one modes is here too, inline, since the shuffled order stages its own
// batches of slots with it.
#include <embree3/rtcore.h>

#include "common/render/tiles.h"
#include "common/view/samples.h"
#include "raycast/embree/embree_renderer.h"
#include "raycast/embree/ray_packets.h"
#include "raycast/embree/tile_scratch.h"

namespace rvr::raycast {

// Packet -> the fixed width the device runs natively; any other mode as it is.
EmbreeMode resolve_mode(EmbreeMode mode, int native_packet_width);

// Camera rays of a tile start at one eye and fan out over a few pixels: coherent. Single rays
// make no use of the flag; shuffled ones are not coherent.
inline RTCIntersectContext mode_context(EmbreeMode mode) {
  return make_context(mode != EmbreeMode::Single && mode != EmbreeMode::Shuffled);
}

// Pass 1: fills scratch.hits for the tile's slots that hit something, and lists them in
// scratch.hit_slots.
void trace_camera_rays(const EmbreeFrameJob& job, const Tile& tile, int slots,
                       TileScratch& scratch);

// Pass 2: fills scratch.visibility for every hit slot and light.
void trace_shadow_rays(const EmbreeFrameJob& job, TileScratch& scratch);

// The stream, single and shuffled modes' staging: one RTCRayHit per inside slot into
// scratch.stream, where sample_of(j) is slot j's sample (a tile's slot_sample, or the shuffled
// order's).
template <class SampleOf>
void stage_camera_rays(const EmbreeFrameJob& job, int slots, SampleOf sample_of,
                       TileScratch& scratch) {
  scratch.stream.clear();
  scratch.stream_slot.clear();
  for (int j = 0; j < slots; ++j) {
    const SlotSample ss = sample_of(j);
    if (!ss.inside) continue;
    const Ray ray = job.camera.ray_through(sample_position(ss.x, ss.y, job.pattern[size_t(ss.s)]));
    RTCRayHit rh;
    set_ray(rh.ray, 0, ray.origin, ray.direction, ray.t_near, ray.t_far);
    clear_hit(rh, 0);
    scratch.stream.push_back(rh);
    scratch.stream_slot.push_back(j);
  }
}

// The staged camera rays one rtcIntersect1 at a time (single and shuffled modes); their hits
// into scratch.hits and scratch.hit_slots.
void intersect_one_by_one(const EmbreeFrameJob& job, TileScratch& scratch);

}  // namespace rvr::raycast

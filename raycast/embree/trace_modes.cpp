// SPDX-License-Identifier: Apache-2.0
// raycast:embree's trace modes: each mode's two passes (camera rays of a tile into hits, shadow
// rays of its hits into visibility) and the one table of modes that names them, dispatches to
// them and lists them for the option, its help text and the benchmark.
#include "raycast/embree/trace_modes.h"

#include <string>
#include <vector>

#include "common/util/error.h"
#include "raycast/shadow_ray.h"

namespace rvr::raycast {

namespace {

// A camera ray's hit into the slot's record, and the slot into the list of hits.
inline void record_hit(TileScratch& scratch, int slot, const Hit& hit) {
  scratch.hits[size_t(slot)] = hit;
  scratch.hit_slots.push_back(uint16_t(slot));
}

// The shadow ray from a hit towards one light.
inline ShadowRay shadow_ray_from(const EmbreeFrameJob& job, const Hit& hit, size_t light) {
  const SurfacePoint surface = surface_point(job.scene.mesh, hit.triangle, hit.b1, hit.b2);
  return make_shadow_ray(job.shading.lights[light], surface.position, surface.normal,
                         job.shadow_offset);
}

// A slot's visibility of one light of `lights`: 0 where its shadow ray was occluded, else 1.
inline void record_visibility(TileScratch& scratch, size_t lights, int slot, size_t light,
                              bool occluded) {
  scratch.visibility[size_t(slot) * lights + light] = occluded ? 0.0f : 1.0f;
}

// ---- Pass 1: camera rays -> hits, one function per mode ------------------------------------

template <int W>
void trace_camera_packets(const EmbreeFrameJob& job, const Tile& tile, int slots,
                          TileScratch& scratch) {
  RTCIntersectContext context = mode_context(job.mode);
  const CameraParams& camera = job.camera.params();
  for (int base = 0; base < slots; base += W) {
    // Lane 0's sample; the packet's lanes follow four to a row of its 4x4 block.
    const SlotSample first = slot_sample(tile, base);
    alignas(64) RTCRayHitNt<W> packet;
    alignas(64) int valid[W];
    int active = 0;
    for (int k = 0; k < W; ++k) {
      const int x = first.x + (k & 3), y = first.y + (k >> 2);
      valid[k] = (x < tile.x1 && y < tile.y1) ? -1 : 0;
      active += valid[k] & 1;
    }
    if (active == 0) continue;
    job.directions.packet(first.s, first.x, first.y, W, packet.ray.dir_x, packet.ray.dir_y,
                          packet.ray.dir_z);
    for (int k = 0; k < W; ++k) {
      set_ray_origin(packet.ray, k, camera.eye, camera.near, camera.far);
      clear_hit(packet, k);
    }
    intersect_packet(valid, job.accel.handle(), &context, packet);
    for (int k = 0; k < W; ++k)
      if (valid[k] && hit_something(packet, k))
        record_hit(scratch, base + k, traced_hit(job.accel, packet, k));
  }
}

void collect_stream_hits(const EmbreeFrameJob& job, TileScratch& scratch) {
  for (size_t i = 0; i < scratch.stream.size(); ++i) {
    const RTCRayHit& rh = scratch.stream[i];
    if (hit_something(rh, 0))
      record_hit(scratch, scratch.stream_slot[i], traced_hit(job.accel, rh, 0));
  }
}

auto tile_slots(const Tile& tile) {
  return [&tile](int slot) { return slot_sample(tile, slot); };
}

void trace_camera_stream(const EmbreeFrameJob& job, const Tile& tile, int slots,
                         TileScratch& scratch) {
  stage_camera_rays(job, slots, tile_slots(tile), scratch);
  RTCIntersectContext context = mode_context(job.mode);
  if (!scratch.stream.empty())
    rtcIntersect1M(job.accel.handle(), &context, scratch.stream.data(),
                   unsigned(scratch.stream.size()), sizeof(RTCRayHit));
  collect_stream_hits(job, scratch);
}

void trace_camera_single(const EmbreeFrameJob& job, const Tile& tile, int slots,
                         TileScratch& scratch) {
  stage_camera_rays(job, slots, tile_slots(tile), scratch);
  intersect_one_by_one(job, scratch);
}

// ---- Pass 2: shadow rays -> visibility ------------------------------------------------------

// Shadow rays go in packets of W consecutive hits (misses need none).
template <int W>
void trace_shadow_packets(const EmbreeFrameJob& job, size_t light, TileScratch& scratch) {
  RTCIntersectContext context = mode_context(job.mode);
  const size_t lights = job.shading.lights.size();
  const size_t count = scratch.hit_slots.size();
  for (size_t base = 0; base < count; base += W) {
    alignas(64) RTCRayNt<W> packet;
    alignas(64) int valid[W];
    for (int k = 0; k < W; ++k) {
      valid[k] = base + size_t(k) < count ? -1 : 0;
      if (!valid[k]) {
        set_ray(packet, k, job.camera.eye(), glm::vec3(0.0f, 0.0f, 1.0f), 0.0f, 0.0f);
        continue;
      }
      const ShadowRay ray =
          shadow_ray_from(job, scratch.hits[scratch.hit_slots[base + size_t(k)]], light);
      set_ray(packet, k, ray.origin, ray.direction, 0.0f, ray.t_far);
    }
    occluded_packet(valid, job.accel.handle(), &context, packet);
    for (int k = 0; k < W; ++k)
      if (valid[k])
        record_visibility(scratch, lights, scratch.hit_slots[base + size_t(k)], light,
                          ray_occluded(packet, k));
  }
}

// Stream mode's shadow rays go in one rtcOccluded1M, single and shuffled modes' one by one.
void trace_shadow_rays_1(const EmbreeFrameJob& job, size_t light, TileScratch& scratch) {
  const size_t lights = job.shading.lights.size();
  scratch.shadow_stream.clear();
  scratch.stream_slot.clear();
  for (const uint16_t j : scratch.hit_slots) {
    const ShadowRay ray = shadow_ray_from(job, scratch.hits[j], light);
    RTCRay r;
    set_ray(r, 0, ray.origin, ray.direction, 0.0f, ray.t_far);
    scratch.shadow_stream.push_back(r);
    scratch.stream_slot.push_back(j);
  }
  RTCIntersectContext context = mode_context(job.mode);
  if (job.mode == EmbreeMode::Stream) {
    if (!scratch.shadow_stream.empty())
      rtcOccluded1M(job.accel.handle(), &context, scratch.shadow_stream.data(),
                    unsigned(scratch.shadow_stream.size()), sizeof(RTCRay));
  } else {
    for (RTCRay& r : scratch.shadow_stream) rtcOccluded1(job.accel.handle(), &context, &r);
  }
  for (size_t i = 0; i < scratch.shadow_stream.size(); ++i)
    record_visibility(scratch, lights, scratch.stream_slot[i], light,
                      ray_occluded(scratch.shadow_stream[i], 0));
}

// ---- The table ------------------------------------------------------------------------------

// A mode's two passes: camera rays for a tile's slots, and shadow rays towards one light.
using CameraRaysPass = void (*)(const EmbreeFrameJob& job, const Tile& tile, int slots,
                                TileScratch& scratch);
using ShadowRaysPass = void (*)(const EmbreeFrameJob& job, size_t light, TileScratch& scratch);

struct ModeEntry {
  EmbreeMode mode;
  std::string_view name;  // the value of option mode
  CameraRaysPass camera_rays;
  ShadowRaysPass shadow_rays;
};

// The one list of trace modes, indexed by EmbreeMode. Packet has no passes of its own: it
// stands for one of the fixed widths, chosen when the job is made (resolve_mode). Shuffled
// has no tiles, so no camera pass over one: the tile driver gives it its own loop, which
// traces one by one as single does.
constexpr ModeEntry kModes[] = {
    {EmbreeMode::Packet, "packet", nullptr, nullptr},
    {EmbreeMode::Packet4, "packet4", trace_camera_packets<4>, trace_shadow_packets<4>},
    {EmbreeMode::Packet8, "packet8", trace_camera_packets<8>, trace_shadow_packets<8>},
    {EmbreeMode::Packet16, "packet16", trace_camera_packets<16>, trace_shadow_packets<16>},
    {EmbreeMode::Stream, "stream", trace_camera_stream, trace_shadow_rays_1},
    {EmbreeMode::Single, "single", trace_camera_single, trace_shadow_rays_1},
    {EmbreeMode::Shuffled, "shuffled", nullptr, trace_shadow_rays_1},
};

constexpr bool modes_indexed_by_mode() {
  for (size_t i = 0; i < std::size(kModes); ++i)
    if (kModes[i].mode != EmbreeMode(i)) return false;
  return true;
}
static_assert(modes_indexed_by_mode(), "kModes[i] must be EmbreeMode(i)'s entry");

const ModeEntry& mode_entry(EmbreeMode mode) { return kModes[size_t(mode)]; }

}  // namespace

void intersect_one_by_one(const EmbreeFrameJob& job, TileScratch& scratch) {
  RTCIntersectContext context = mode_context(job.mode);
  for (RTCRayHit& rh : scratch.stream) rtcIntersect1(job.accel.handle(), &context, &rh);
  collect_stream_hits(job, scratch);
}

EmbreeMode resolve_mode(EmbreeMode mode, int native_packet_width) {
  if (mode != EmbreeMode::Packet) return mode;
  return native_packet_width >= 16  ? EmbreeMode::Packet16
         : native_packet_width >= 8 ? EmbreeMode::Packet8
                                    : EmbreeMode::Packet4;
}

void trace_camera_rays(const EmbreeFrameJob& job, const Tile& tile, int slots,
                       TileScratch& scratch) {
  scratch.hit_slots.clear();
  mode_entry(job.mode).camera_rays(job, tile, slots, scratch);
}

void trace_shadow_rays(const EmbreeFrameJob& job, TileScratch& scratch) {
  const ShadowRaysPass pass = mode_entry(job.mode).shadow_rays;
  for (size_t light = 0; light < job.shading.lights.size(); ++light) pass(job, light, scratch);
}

std::string_view to_string(EmbreeMode mode) { return mode_entry(mode).name; }

EmbreeMode parse_embree_mode(std::string_view name) {
  for (const ModeEntry& entry : kModes)
    if (entry.name == name) return entry.mode;
  throw_input_error("raycast:embree: option mode='" + std::string(name) +
                    "' is not valid; choose one of: " + embree_mode_names(", "));
}

std::string embree_mode_names(std::string_view separator) {
  std::string names;
  for (const ModeEntry& entry : kModes) {
    if (!names.empty()) names += separator;
    names += entry.name;
  }
  return names;
}

std::vector<EmbreeMode> embree_modes() {
  std::vector<EmbreeMode> modes;
  for (const ModeEntry& entry : kModes) modes.push_back(entry.mode);
  return modes;
}

}  // namespace rvr::raycast

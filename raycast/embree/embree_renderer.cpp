// raycast:embree. Structure after Embree's tutorials (tutorials/common/tutorial/tutorial_device:
// renderFrameStandard -> renderTileTask -> renderPixelStandard), with each tile traced as a
// small wavefront: all camera rays, then all shadow rays, then shading, so that Embree sees
// whole packets or streams and shading runs over a tight loop.
#include "raycast/embree/embree_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "common/frame/frame.h"
#include "common/render/culling.h"
#include "common/render/tiles.h"
#include "common/shading/shade_batch.h"
#include "common/util/error.h"
#include "common/util/parallel.h"
#include "common/util/streaming_copy.h"
#include "common/view/samples.h"
#include "raycast/cast_frame.h"
#include "raycast/embree/pixel_order.h"
#include "raycast/memory_estimate.h"
#include "raycast/renderers.h"
#include "raycast/settings_check.h"
#include "raycast/shadow_ray.h"

namespace rvr::raycast {

namespace {

// Tiles are 16 pixels square: sixteen 4x4-pixel blocks of 16 samples each. 16 pixels make a
// tile row of whole cache lines in each of the frame's buffers (16 colours are 192 bytes), so
// a finished tile goes out with non-temporal stores (copy_tile_image).
constexpr int kEmbreeTileSize = 16;
constexpr int kBlocksPerTileRow = kEmbreeTileSize / 4;
constexpr int kSlotsPerTilePerSample = kEmbreeTileSize * kEmbreeTileSize;

// Slot j of a tile: sample s = j / 256; within it sixteen 4x4 blocks (left-right, top-bottom);
// within a block 16 lanes, row by row. A packet of 16 is one block, of 8 half a block (4x2),
// of 4 one block row, so each packet covers a compact patch of the image.
struct SlotSample {
  int x, y, s;
  bool inside;  // false for slots past the image's right or bottom edge
};

inline SlotSample slot_sample(const Tile& tile, int slot) {
  const int s = slot / kSlotsPerTilePerSample;
  const int r = slot % kSlotsPerTilePerSample;
  const int block = r / 16, lane = r % 16;
  const int x = tile.x0 + (block % kBlocksPerTileRow) * 4 + lane % 4;
  const int y = tile.y0 + (block / kBlocksPerTileRow) * 4 + lane / 4;
  return {x, y, s, x < tile.x1 && y < tile.y1};
}

// A tile's samples are shaded into a small Frame of the tile's size (TileScratch::image), built
// in cache and copied out whole: every sample of the frame is written once, in full cache
// lines, with nothing read first (common/util/streaming_copy.h). Between tiles the image holds
// misses: a tile's hits are stored over them, the rows copied out, and the hit samples set back
// to misses; or, after a tile whose every sample was a hit, its hits, which the next tile
// stores over if it too hits everywhere and clears first if not (keep_misses_only).
size_t tile_image_index(const Tile& tile, const SlotSample& ss, const Frame& image) {
  return image.index(ss.x - tile.x0, ss.y - tile.y0, ss.s);
}

// The tile's rows of `image` into the frame, whose samples there they replace.
void copy_tile_image(const Frame& image, const Tile& tile, Frame& frame) {
  const size_t row_samples = size_t(tile.x1 - tile.x0) * size_t(image.spp);
  for (int y = tile.y0; y < tile.y1; ++y) {
    const size_t from = image.index(0, y - tile.y0), to = frame.index(tile.x0, y);
    streaming_copy(&frame.color[to], &image.color[from], row_samples * sizeof(glm::vec3));
    streaming_copy(&frame.depth[to], &image.depth[from], row_samples * sizeof(float));
    streaming_copy(&frame.triangle[to], &image.triangle[from], row_samples * sizeof(uint32_t));
  }
}

// One worker's scratch, reused from tile to tile: no allocation per pixel.
struct alignas(64) TileScratch {
  std::vector<Hit> hits;          // per slot
  std::vector<float> visibility;  // per slot x light: 1 lit, 0 in shadow
  std::vector<RTCRayHit> stream;  // stream and single modes: the camera rays
  std::vector<RTCRay> shadow_stream;
  std::vector<int> stream_slot;     // which slot each stream entry belongs to
  std::vector<uint16_t> hit_slots;  // the slots whose camera ray hit, in slot order
  std::unique_ptr<ShadeBatch> batch;
  Frame image;  // kEmbreeTileSize square: the tile being shaded
  // The image still holds the last tile's hits: every one of its samples was a hit, so they
  // were left in place, for a next tile that hits everywhere too to store over.
  bool image_holds_hits = false;
  RayCounters counters;
};

RTCIntersectContext make_context(EmbreeMode mode) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  // Camera rays of a tile start at one eye and fan out over a few pixels: coherent. Single
  // rays make no use of the flag; shuffled ones are not coherent.
  if (mode != EmbreeMode::Single && mode != EmbreeMode::Shuffled)
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  return context;
}

// Embree's packet entry points by width N (4, 8 or 16).
template <int N>
void intersect_packet(const int* valid, RTCScene scene, RTCIntersectContext* context,
                      RTCRayHitNt<N>& packet) {
  static_assert(N == 4 || N == 8 || N == 16);
  if constexpr (N == 4)
    rtcIntersect4(valid, scene, context, reinterpret_cast<RTCRayHit4*>(&packet));
  if constexpr (N == 8)
    rtcIntersect8(valid, scene, context, reinterpret_cast<RTCRayHit8*>(&packet));
  if constexpr (N == 16)
    rtcIntersect16(valid, scene, context, reinterpret_cast<RTCRayHit16*>(&packet));
}
template <int N>
void occluded_packet(const int* valid, RTCScene scene, RTCIntersectContext* context,
                     RTCRayNt<N>& packet) {
  static_assert(N == 4 || N == 8 || N == 16);
  if constexpr (N == 4) rtcOccluded4(valid, scene, context, reinterpret_cast<RTCRay4*>(&packet));
  if constexpr (N == 8) rtcOccluded8(valid, scene, context, reinterpret_cast<RTCRay8*>(&packet));
  if constexpr (N == 16) rtcOccluded16(valid, scene, context, reinterpret_cast<RTCRay16*>(&packet));
}

// A lane of a packet (or a single ray) from origin, direction and range.
template <class Packet>
inline void set_lane(Packet& r, int k, glm::vec3 origin, glm::vec3 direction, float t_near,
                     float t_far) {
  r.org_x[k] = origin.x;
  r.org_y[k] = origin.y;
  r.org_z[k] = origin.z;
  r.tnear[k] = t_near;
  r.dir_x[k] = direction.x;
  r.dir_y[k] = direction.y;
  r.dir_z[k] = direction.z;
  r.time[k] = 0.0f;
  r.tfar[k] = t_far;
  r.mask[k] = 0xFFFFFFFFu;
  r.id[k] = 0;
  r.flags[k] = 0;
}

inline void set_ray(RTCRay& r, glm::vec3 origin, glm::vec3 direction, float t_near, float t_far) {
  r.org_x = origin.x;
  r.org_y = origin.y;
  r.org_z = origin.z;
  r.tnear = t_near;
  r.dir_x = direction.x;
  r.dir_y = direction.y;
  r.dir_z = direction.z;
  r.time = 0.0f;
  r.tfar = t_far;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
}

// ---- Pass 1: camera rays -> hits, one function per mode ------------------------------------

template <int W>
void trace_camera_packets(const EmbreeFrameJob& job, const Tile& tile, int slots,
                          TileScratch& scratch) {
  RTCIntersectContext context = make_context(job.mode);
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
      packet.ray.org_x[k] = camera.eye.x;
      packet.ray.org_y[k] = camera.eye.y;
      packet.ray.org_z[k] = camera.eye.z;
      packet.ray.tnear[k] = camera.near;
      packet.ray.time[k] = 0.0f;
      packet.ray.tfar[k] = camera.far;
      packet.ray.mask[k] = 0xFFFFFFFFu;
      packet.ray.id[k] = 0;
      packet.ray.flags[k] = 0;
      packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    intersect_packet(valid, job.accel.handle(), &context, packet);
    for (int k = 0; k < W; ++k) {
      if (!valid[k] || packet.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
      // t is the view depth: camera rays have dot(direction, forward) == 1 (common/view/camera.h).
      scratch.hits[size_t(base + k)] = Hit{job.accel.triangle_id(packet.hit.primID[k]),
                                           packet.hit.u[k], packet.hit.v[k], packet.ray.tfar[k]};
      scratch.hit_slots.push_back(uint16_t(base + k));
    }
  }
}

// Stream, single and shuffled modes share the staging: one RTCRayHit per inside slot, where
// sample_of(j) is slot j's sample (a tile's slot_sample, or the shuffled order's).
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
    set_ray(rh.ray, ray.origin, ray.direction, ray.t_near, ray.t_far);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    scratch.stream.push_back(rh);
    scratch.stream_slot.push_back(j);
  }
}

void collect_stream_hits(const EmbreeFrameJob& job, TileScratch& scratch) {
  for (size_t i = 0; i < scratch.stream.size(); ++i) {
    const RTCRayHit& rh = scratch.stream[i];
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
    const int slot = scratch.stream_slot[i];
    scratch.hits[size_t(slot)] =
        Hit{job.accel.triangle_id(rh.hit.primID), rh.hit.u, rh.hit.v, rh.ray.tfar};
    scratch.hit_slots.push_back(uint16_t(slot));
  }
}

auto tile_slots(const Tile& tile) {
  return [&tile](int slot) { return slot_sample(tile, slot); };
}

void trace_camera_stream(const EmbreeFrameJob& job, const Tile& tile, int slots,
                         TileScratch& scratch) {
  stage_camera_rays(job, slots, tile_slots(tile), scratch);
  RTCIntersectContext context = make_context(job.mode);
  if (!scratch.stream.empty())
    rtcIntersect1M(job.accel.handle(), &context, scratch.stream.data(),
                   unsigned(scratch.stream.size()), sizeof(RTCRayHit));
  collect_stream_hits(job, scratch);
}

// The staged rays one rtcIntersect1 at a time (single and shuffled modes).
void intersect_one_by_one(const EmbreeFrameJob& job, TileScratch& scratch) {
  RTCIntersectContext context = make_context(job.mode);
  for (RTCRayHit& rh : scratch.stream) rtcIntersect1(job.accel.handle(), &context, &rh);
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
  RTCIntersectContext context = make_context(job.mode);
  const size_t lights = job.shading.lights.size();
  const size_t count = scratch.hit_slots.size();
  for (size_t base = 0; base < count; base += W) {
    alignas(64) RTCRayNt<W> packet;
    alignas(64) int valid[W];
    for (int k = 0; k < W; ++k) {
      valid[k] = base + size_t(k) < count ? -1 : 0;
      if (!valid[k]) {
        set_lane(packet, k, job.camera.eye(), glm::vec3(0.0f, 0.0f, 1.0f), 0.0f, 0.0f);
        continue;
      }
      const Hit& hit = scratch.hits[scratch.hit_slots[base + size_t(k)]];
      const SurfacePoint surface = surface_point(job.scene.mesh, hit.triangle, hit.b1, hit.b2);
      const ShadowRay ray = make_shadow_ray(job.shading.lights[light], surface.position,
                                            surface.normal, job.shadow_offset);
      set_lane(packet, k, ray.origin, ray.direction, 0.0f, ray.t_far);
    }
    occluded_packet(valid, job.accel.handle(), &context, packet);
    // Embree marks an occluded ray by setting its tfar to -inf.
    for (int k = 0; k < W; ++k)
      if (valid[k])
        scratch.visibility[size_t(scratch.hit_slots[base + size_t(k)]) * lights + light] =
            packet.tfar[k] == -std::numeric_limits<float>::infinity() ? 0.0f : 1.0f;
  }
}

void trace_shadow_rays_1(const EmbreeFrameJob& job, size_t light, TileScratch& scratch) {
  const size_t lights = job.shading.lights.size();
  scratch.shadow_stream.clear();
  scratch.stream_slot.clear();
  for (const uint16_t j : scratch.hit_slots) {
    const Hit& hit = scratch.hits[j];
    const SurfacePoint surface = surface_point(job.scene.mesh, hit.triangle, hit.b1, hit.b2);
    const ShadowRay ray = make_shadow_ray(job.shading.lights[light], surface.position,
                                          surface.normal, job.shadow_offset);
    RTCRay r;
    set_ray(r, ray.origin, ray.direction, 0.0f, ray.t_far);
    scratch.shadow_stream.push_back(r);
    scratch.stream_slot.push_back(j);
  }
  RTCIntersectContext context = make_context(job.mode);
  if (job.mode == EmbreeMode::Stream) {
    if (!scratch.shadow_stream.empty())
      rtcOccluded1M(job.accel.handle(), &context, scratch.shadow_stream.data(),
                    unsigned(scratch.shadow_stream.size()), sizeof(RTCRay));
  } else {
    for (RTCRay& r : scratch.shadow_stream) rtcOccluded1(job.accel.handle(), &context, &r);
  }
  for (size_t i = 0; i < scratch.shadow_stream.size(); ++i)
    scratch.visibility[size_t(scratch.stream_slot[i]) * lights + light] =
        scratch.shadow_stream[i].tfar == -std::numeric_limits<float>::infinity() ? 0.0f : 1.0f;
}

// ---- The trace modes ------------------------------------------------------------------------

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
// has no tiles, so no camera pass over one: run_frame gives it its own loop
// (render_shuffled_batch), which traces one by one as single does.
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

EmbreeMode resolve_mode(EmbreeMode mode, int native_packet_width) {
  if (mode != EmbreeMode::Packet) return mode;
  return native_packet_width >= 16  ? EmbreeMode::Packet16
         : native_packet_width >= 8 ? EmbreeMode::Packet8
                                    : EmbreeMode::Packet4;
}

// Pass 1: fills scratch.hits for the slots that hit something, and lists them in
// scratch.hit_slots.
void trace_camera_rays(const EmbreeFrameJob& job, const Tile& tile, int slots,
                       TileScratch& scratch) {
  scratch.hit_slots.clear();
  mode_entry(job.mode).camera_rays(job, tile, slots, scratch);
}

// Pass 2: fills scratch.visibility for every hit slot and light.
void trace_shadow_rays(const EmbreeFrameJob& job, TileScratch& scratch) {
  const ShadowRaysPass pass = mode_entry(job.mode).shadow_rays;
  for (size_t light = 0; light < job.shading.lights.size(); ++light) pass(job, light, scratch);
}

// ---- Tile and frame ------------------------------------------------------------------------

// How much of a tile's work runs: the renderer's is Shade; the other two are the benchmark's
// decomposition of it (render_embree_frame, store_embree_frame, trace_embree_frame).
enum class TileWork {
  Trace,  // pass 1 alone; the hits are counted, nothing is stored
  Store,  // the tile image stored as Shade stores it, each hit white: no fetch, no shading
  Shade,  // everything
};

inline Hit miss_hit() { return {kNoTriangle, 0.0f, 0.0f, std::numeric_limits<float>::infinity()}; }

// Pass 3: the hits stored into `target` at index_of(slot) in hit_slots' order: their depths
// and ids, and their colours shaded kShadeLanes at a time in SIMD lanes
// (common/shading/shade_batch.h), written by the batch straight into the target's colours, or white
// (Store).
template <TileWork Work, class IndexOf>
void shade_hits(const EmbreeFrameJob& job, TileScratch& scratch, Frame& target, IndexOf index_of) {
  const size_t lights = job.shading.lights.size();
  const size_t count = scratch.hit_slots.size();
  for (size_t first = 0; first < count; first += kShadeLanes) {
    const size_t last = std::min(count, first + kShadeLanes);
    size_t at[kShadeLanes];
    for (size_t h = first; h < last; ++h) {
      const uint16_t j = scratch.hit_slots[h];
      const Hit& hit = scratch.hits[j];
      const size_t i = at[h - first] = index_of(j);
      target.depth[i] = hit.depth;
      target.triangle[i] = hit.triangle;
      if constexpr (Work == TileWork::Shade) {
        const float* lit = job.shadows ? &scratch.visibility[size_t(j) * lights] : nullptr;
        scratch.batch->add(job.scene.mesh, hit, lit);
      } else {
        target.color[i] = glm::vec3(1.0f);
      }
    }
    if constexpr (Work == TileWork::Shade) scratch.batch->shade(target.color.data(), at);
  }
}

void count_shaded(const EmbreeFrameJob& job, uint64_t hits, RayCounters& counters) {
  counters.shaded += hits;
  if (job.shadows) counters.shadow_rays += hits * job.shading.lights.size();
}

// The tile image as misses everywhere, where the last tile left its hits in it.
void keep_misses_only(const EmbreeFrameJob& job, TileScratch& scratch) {
  if (!scratch.image_holds_hits) return;
  scratch.image.clear(0, scratch.image.sample_count(), job.shading.background);
  scratch.image_holds_hits = false;
}

// Tile: pass 1 camera rays, pass 2 shadow rays, pass 3 shade into the tile's image, which then
// replaces the tile's samples in the frame: the frame is not cleared before a render
// (Frame::resize_for_overwrite), each tile writes all of its samples, misses too.
template <TileWork Work>
uint64_t render_tile(const EmbreeFrameJob& job, const Tile& tile, Frame* frame,
                     TileScratch& scratch) {
  constexpr bool kStores = Work != TileWork::Trace;
  const int spp = int(job.pattern.size());
  const int slots = kSlotsPerTilePerSample * spp;
  RayCounters& counters = scratch.counters;
  counters.rays += uint64_t(tile.x1 - tile.x0) * uint64_t(tile.y1 - tile.y0) * uint64_t(spp);
  scratch.hit_slots.clear();

  Frame& image = scratch.image;
  // A tile off the scene's projected bounds: every ray misses.
  if (tile.x1 <= job.covered.x || tile.x0 >= job.covered.z || tile.y1 <= job.covered.y ||
      tile.y0 >= job.covered.w) {
    if constexpr (kStores) {
      keep_misses_only(job, scratch);
      copy_tile_image(image, tile, *frame);
    }
    return 0;
  }

  // Pass 1: every camera ray of the tile.
  trace_camera_rays(job, tile, slots, scratch);
  const uint64_t hits = scratch.hit_slots.size();
  if constexpr (!kStores) return hits;
  // Every sample a hit: each is stored over whatever the image holds.
  const bool all_hit =
      hits == uint64_t(tile.x1 - tile.x0) * uint64_t(tile.y1 - tile.y0) * uint64_t(spp);
  if (!all_hit) keep_misses_only(job, scratch);

  // Pass 2: one shadow ray per light from every hit.
  if (Work == TileWork::Shade && job.shadows) trace_shadow_rays(job, scratch);

  // Pass 3: shade the hits into the tile's image over its misses; copy the image out, and put
  // its misses back, unless every sample was a hit (the next tile puts them back if it needs
  // them: most tiles of a surface that fills the view hit everywhere too).
  shade_hits<Work>(job, scratch, image,
                   [&](int j) { return tile_image_index(tile, slot_sample(tile, j), image); });
  copy_tile_image(image, tile, *frame);
  scratch.image_holds_hits = all_hit;
  if (!all_hit)
    for (const uint16_t j : scratch.hit_slots)
      image.store(tile_image_index(tile, slot_sample(tile, j), image), miss_hit(),
                  job.shading.background);
  if constexpr (Work == TileWork::Shade) count_shaded(job, hits, counters);
  return hits;
}

// ---- Shuffled order: single rays over the whole frame, no tiles ----------------------------

// A worker's batch of the shuffled order: as many pixels as a tile has, so that its slots fit
// the same scratch. Its samples lie anywhere in the frame and are stored there one by one.
constexpr int kShuffledBatchPixels = kEmbreeTileSize * kEmbreeTileSize;

struct ShuffledBatch {
  size_t first;  // into job.pixel_order
  int pixels;
};

// Slot j of a batch: sample s = j / pixels of the batch's pixel j % pixels, sample by sample
// as in a tile. A pixel off the scene's projected bounds casts no ray, as a tile there casts
// none: it is a miss.
inline SlotSample shuffled_sample(const EmbreeFrameJob& job, const ShuffledBatch& batch, int slot) {
  const uint32_t pixel = job.pixel_order[batch.first + size_t(slot % batch.pixels)];
  const uint32_t width = uint32_t(job.camera.width());
  const int x = int(pixel % width), y = int(pixel / width);
  const glm::ivec4& c = job.covered;
  return {x, y, slot / batch.pixels, x >= c.x && x < c.z && y >= c.y && y < c.w};
}

// A batch: its camera rays one by one, its shadow rays one by one, its hits shaded as a tile's
// are and stored into the frame, then its misses.
template <TileWork Work>
uint64_t render_shuffled_batch(const EmbreeFrameJob& job, const ShuffledBatch& batch, Frame* frame,
                               TileScratch& scratch) {
  const int slots = batch.pixels * int(job.pattern.size());
  const auto sample_of = [&](int slot) { return shuffled_sample(job, batch, slot); };
  scratch.counters.rays += uint64_t(slots);
  scratch.hit_slots.clear();
  stage_camera_rays(job, slots, sample_of, scratch);
  intersect_one_by_one(job, scratch);
  const uint64_t hits = scratch.hit_slots.size();
  if constexpr (Work == TileWork::Trace) return hits;

  if (Work == TileWork::Shade && job.shadows) trace_shadow_rays(job, scratch);
  Frame& f = *frame;
  shade_hits<Work>(job, scratch, f, [&](int j) {
    const SlotSample ss = sample_of(j);
    return f.index(ss.x, ss.y, ss.s);
  });
  // hit_slots is in slot order: the slots between its entries are the misses.
  const size_t count = scratch.hit_slots.size();
  size_t next_hit = 0;
  for (int j = 0; j < slots; ++j) {
    if (next_hit < count && scratch.hit_slots[next_hit] == j) {
      ++next_hit;
      continue;
    }
    const SlotSample ss = sample_of(j);
    f.store(f.index(ss.x, ss.y, ss.s), miss_hit(), job.shading.background);
  }
  if constexpr (Work == TileWork::Shade) count_shaded(job, hits, scratch.counters);
  return hits;
}

// A batch's time, shared out over its samples (rounded down), into Frame::cost.
void book_batch_time(const EmbreeFrameJob& job, const ShuffledBatch& batch, int64_t nanoseconds,
                     Frame& frame) {
  const int slots = batch.pixels * frame.spp;
  const uint32_t share =
      uint32_t(std::min<uint64_t>(uint64_t(nanoseconds) / uint64_t(slots), UINT32_MAX));
  for (int j = 0; j < slots; ++j) {
    const SlotSample ss = shuffled_sample(job, batch, j);
    frame.cost[frame.index(ss.x, ss.y, ss.s)] = share;
  }
}

// A tile's time, shared out over its samples (rounded down), into Frame::cost.
void book_tile_time(const Tile& tile, int64_t nanoseconds, Frame& frame) {
  const uint64_t samples = uint64_t(tile.x1 - tile.x0) * uint64_t(tile.y1 - tile.y0) * frame.spp;
  const uint32_t share = uint32_t(std::min<uint64_t>(uint64_t(nanoseconds) / samples, UINT32_MAX));
  for (int y = tile.y0; y < tile.y1; ++y)
    std::fill_n(frame.cost.begin() + std::ptrdiff_t(frame.index(tile.x0, y)),
                size_t(tile.x1 - tile.x0) * size_t(frame.spp), share);
}

template <TileWork Work>
uint64_t run_frame(const EmbreeFrameJob& job, Frame* frame, std::vector<TileScratch>& scratch) {
  const int spp = int(job.pattern.size());
  const size_t slots = size_t(kSlotsPerTilePerSample) * size_t(spp);
  scratch.resize(size_t(job.threads));
  for (TileScratch& s : scratch) {
    s.hits.resize(slots);
    s.visibility.assign(slots * job.shading.lights.size(), 1.0f);
    s.stream.reserve(slots);
    s.shadow_stream.reserve(slots);
    s.stream_slot.reserve(slots);
    s.hit_slots.reserve(slots);
    if (Work == TileWork::Shade) s.batch = std::make_unique<ShadeBatch>(job.shading);  // one frame
    if (Work != TileWork::Trace) {
      s.image.reset(kEmbreeTileSize, kEmbreeTileSize, spp, job.shading.background, false, nullptr);
      s.image_holds_hits = false;
    }
  }
  std::vector<uint64_t> hits(size_t(job.threads), 0);
  // One tile or batch on `worker`, timed when the frame collects cost (time per tile).
  const auto run = [&](int worker, auto&& render_unit, auto&& book_time) {
    const bool timed = frame && !frame->cost.empty();
    const int64_t start = timed ? monotonic_ns() : 0;
    hits[size_t(worker)] += render_unit(scratch[size_t(worker)]);
    if (timed) book_time(monotonic_ns() - start);
  };
  if (job.mode == EmbreeMode::Shuffled) {
    // The batches as the tiles of a one-row image, each one pixel wide.
    const size_t pixels = job.pixel_order.size();
    const int batches = int((pixels + kShuffledBatchPixels - 1) / kShuffledBatchPixels);
    for_each_tile(
        batches, 1, job.threads,
        [&](const Tile& t, int worker) {
          const size_t first = size_t(t.x0) * kShuffledBatchPixels;
          const ShuffledBatch batch{first,
                                    int(std::min<size_t>(kShuffledBatchPixels, pixels - first))};
          run(
              worker,
              [&](TileScratch& s) { return render_shuffled_batch<Work>(job, batch, frame, s); },
              [&](int64_t ns) { book_batch_time(job, batch, ns, *frame); });
        },
        1, job.progress);  // a batch counts as a tile
  } else {
    for_each_tile(
        job.camera.width(), job.camera.height(), job.threads,
        [&](const Tile& tile, int worker) {
          run(
              worker, [&](TileScratch& s) { return render_tile<Work>(job, tile, frame, s); },
              [&](int64_t ns) { book_tile_time(tile, ns, *frame); });
        },
        kEmbreeTileSize, job.progress);
  }
  job.accel.throw_if_error(Work == TileWork::Shade ? "rendering" : "tracing");
  uint64_t total = 0;
  for (uint64_t h : hits) total += h;
  return total;
}

}  // namespace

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

namespace {

// The pixels the box of everything Embree holds can reach: the bounding rectangle of its eight
// projected corners, widened by kCoverMargin pixels for the rounding of the projection
// (common/view/camera.h: 1e-3 pixel). The whole image when a corner is not in front of the eye.
constexpr int kCoverMargin = 2;

glm::ivec4 covered_pixels(const EmbreeScene& accel, const Camera& camera) {
  const glm::ivec4 all(0, 0, camera.width(), camera.height());
  RTCBounds b;
  rtcGetSceneBounds(accel.handle(), &b);
  if (!(b.lower_x <= b.upper_x && b.lower_y <= b.upper_y && b.lower_z <= b.upper_z))
    return glm::ivec4(0);  // empty scene: nothing to hit anywhere
  glm::vec2 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p(corner & 1 ? b.upper_x : b.lower_x, corner & 2 ? b.upper_y : b.lower_y,
                      corner & 4 ? b.upper_z : b.lower_z);
    if (!(camera.depth_of(p) > 1e-3f * camera.params().near)) return all;
    const glm::vec2 r = camera.project_to_raster(p);
    lo = glm::min(lo, r);
    hi = glm::max(hi, r);
  }
  if (!(std::isfinite(lo.x) && std::isfinite(lo.y) && std::isfinite(hi.x) && std::isfinite(hi.y)))
    return all;
  auto clamp_x = [&](float v) { return int(std::clamp(v, 0.0f, float(camera.width()))); };
  auto clamp_y = [&](float v) { return int(std::clamp(v, 0.0f, float(camera.height()))); };
  return {clamp_x(std::floor(lo.x) - kCoverMargin), clamp_y(std::floor(lo.y) - kCoverMargin),
          clamp_x(std::ceil(hi.x) + kCoverMargin), clamp_y(std::ceil(hi.y) + kCoverMargin)};
}

}  // namespace

EmbreeFrameJob::EmbreeFrameJob(const EmbreeScene& accel_, const Scene& scene_,
                               const RenderSettings& settings, EmbreeMode mode_)
    : accel(accel_),
      scene(scene_),
      camera(make_camera(scene_, settings)),
      shading(make_shading_context(scene_, camera, settings.shading)),
      pattern(sample_pattern_sixteenths(settings.spp)),
      directions(camera, pattern, camera.width(), camera.height(), kEmbreeTileSize),
      mode(resolve_mode(mode_, accel_.native_packet_width())),
      pixel_order(mode == EmbreeMode::Shuffled
                      ? shuffled_pixel_order(camera.width(), camera.height())
                      : std::vector<uint32_t>{}),
      shadows(settings.shadows),
      shadow_offset(raycast::shadow_offset(scene_.bounds())),
      threads(resolve_thread_count(settings.threads)),
      covered(covered_pixels(accel_, camera)),
      progress(settings.progress) {}

void render_embree_frame(const EmbreeFrameJob& job, Frame& frame, Stats& stats) {
  std::vector<TileScratch> scratch;
  run_frame<TileWork::Shade>(job, &frame, scratch);
  std::vector<RayCounters> counters;
  for (const TileScratch& s : scratch) counters.push_back(s.counters);
  add_counters(stats, counters, frame.sample_count(), false);
}

void store_embree_frame(const EmbreeFrameJob& job, Frame& frame) {
  std::vector<TileScratch> scratch;
  run_frame<TileWork::Store>(job, &frame, scratch);
}

uint64_t trace_embree_frame(const EmbreeFrameJob& job) {
  std::vector<TileScratch> scratch;
  return run_frame<TileWork::Trace>(job, nullptr, scratch);
}

namespace {

// Option mode's values: the names of the modes' table.
std::vector<std::string> mode_choices() {
  std::vector<std::string> names;
  for (EmbreeMode mode : embree_modes()) names.emplace_back(to_string(mode));
  return names;
}

}  // namespace

namespace {

class EmbreeRenderer final : public Renderer {
 public:
  std::string_view name() const override { return "raycast:embree"; }

  const OptionTable& options() const override {
    static const OptionTable table(
        "option",
        {choice_option("quality", "medium", {"low", "medium", "high"}, "the BVH build quality"),
         choice_option("mode", std::string(to_string(kDefaultEmbreeMode)), mode_choices(),
                       "how rays are traced: packets of the native width or of 4, 8 or 16, "
                       "rtcIntersect1M over a tile, one by one, or one by one in a shuffled "
                       "pixel order (no tiles)")});
    return table;
  }

  void render_into(const Scene& scene, const RenderSettings& settings, Stats& stats,
                   Frame& frame) const override {
    // Step 1: settings and options.
    const OptionValues option_values = check_settings(settings, *this);
    // Embree does not report how many triangles a ray was tested against: its cost is time,
    // per tile (common/render/cost_measure.h).
    resolve_cost_measure(name(), settings.cost_measure, {CostMeasure::TileTime});
    const RTCBuildQuality quality = parse_build_quality(option_values.choice("quality"));
    const EmbreeMode mode = parse_embree_mode(option_values.choice("mode"));
    const Camera camera = make_camera(scene, settings);

    // Step 2: the BVH over the kept triangles, its memory booked through Embree's monitor.
    std::unique_ptr<EmbreeScene> accel;
    {
      PhaseTimer timer(stats, Phase::Build);
      const std::vector<uint32_t> triangles =
          kept_triangles(scene.mesh, camera.eye(), settings.cull_backfaces, stats);
      accel = std::make_unique<EmbreeScene>(scene.mesh, triangles, quality,
                                            resolve_thread_count(settings.threads), &stats.memory);
    }

    // Step 3: trace and shade every tile.
    const EmbreeFrameJob job(*accel, scene, settings, mode);
    frame.resize_for_overwrite(settings.width, settings.height, settings.spp, settings.collect_cost,
                               &stats.memory);
    {
      PhaseTimer timer(stats, Phase::Render);
      render_embree_frame(job, frame, stats);
    }
  }

  MemoryEstimate estimate_memory(size_t triangles, size_t vertices,
                                 const RenderSettings& settings) const override {
    MemoryEstimate e;
    e.scene_bytes = mesh_bytes(triangles, vertices);
    // Embree's copies of vertices (12 bytes each) and indices (12), plus the BVH and its leaves,
    // per triangle between what the memory monitor reports on the bunny and on the 1M-triangle
    // sphere (bench_raycast's embree_build/*: bvh_MiB; bench/raycast/README.md).
    constexpr uint64_t kEmbreeBytesPerTriangle = 110;
    e.acceleration_bytes =
        uint64_t(vertices) * 12 + uint64_t(triangles) * (12 + kEmbreeBytesPerTriangle);
    e.framebuffer_bytes = frame_bytes(settings);
    // mode=shuffled holds its pixel order beside the frame: 4 bytes a pixel.
    const auto mode = settings.options.find("mode");
    if (mode != settings.options.end() && mode->second == to_string(EmbreeMode::Shuffled))
      e.framebuffer_bytes +=
          uint64_t(settings.width) * uint64_t(settings.height) * sizeof(uint32_t);
    return e;
  }
};

}  // namespace

std::unique_ptr<Renderer> make_embree_renderer() { return std::make_unique<EmbreeRenderer>(); }

}  // namespace rvr::raycast

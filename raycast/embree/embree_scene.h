// SPDX-License-Identifier: Apache-2.0
#pragma once
// An Embree 3 device and a built BVH over a scene's triangles: what raycast:embree renders
// from. Built once per render (timed as Phase::Build), or once outside a benchmark's loop.
//
//  - RTC_SCENE_FLAG_ROBUST: Embree's watertight mode, so no ray slips between two triangles
//    that share an edge (docs/design.md, Fill rule).
//  - One error callback on the device (rtcSetDeviceErrorFunction) records the first error;
//    throw_if_error() turns it into an exception after each group of calls, so no exception
//    ever unwinds through Embree's C interface.
//  - A memory monitor (rtcSetDeviceMemoryMonitorFunction) books every byte Embree allocates
//    under MemoryCategory::AccelerationStructure of the given ledger.
//  - The BVH build runs inside a TBB arena of exactly `threads` threads (common/util/parallel.h).
#include <embree3/rtcore.h>

#include <cstdint>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/render/stats.h"
#include "common/scene/scene.h"

namespace rvr::raycast {

// An error Embree reported through the device's error callback.
class EmbreeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string_view to_string(RTCError code);

// What the device error callback writes to: the first error, until throw_if_error() reads it.
struct EmbreeErrorState {
  std::mutex mutex;
  RTCError code = RTC_ERROR_NONE;
  std::string message;
};

class EmbreeScene {
 public:
  // Builds the BVH over `triangles` (ids into mesh; ascending). Throws EmbreeError, or
  // InputError when Embree runs out of memory.
  EmbreeScene(const TriangleMesh& mesh, const std::vector<uint32_t>& triangles,
              RTCBuildQuality quality, int threads, MemoryLedger* ledger);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene handle() const { return scene_; }
  // The global triangle id of Embree's primitive `prim`.
  uint32_t triangle_id(unsigned prim) const { return ids_.empty() ? prim : ids_[prim]; }
  // Widest ray packet the device's ISA runs natively: 16 (AVX-512), 8 (AVX) or 4 (SSE).
  int native_packet_width() const { return packet_width_; }
  size_t triangle_count() const { return triangle_count_; }

  // Throws when the error callback recorded an error since the last call; `during` says
  // what was being done ("building the BVH", "rendering").
  void throw_if_error(std::string_view during) const;

 private:
  void build(const TriangleMesh& mesh, const std::vector<uint32_t>& triangles,
             RTCBuildQuality quality, int threads, MemoryLedger* ledger);

  mutable EmbreeErrorState errors_;  // the callback's user pointer: the object must not move
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::vector<uint32_t> ids_;  // prim -> triangle id; empty when every triangle is kept
  size_t triangle_count_ = 0;
  int packet_width_ = 4;
};

// "low" | "medium" | "high" -> Embree's build quality (medium is Embree's default).
RTCBuildQuality parse_build_quality(std::string_view name);

}  // namespace rvr::raycast

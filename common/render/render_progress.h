// SPDX-License-Identifier: Apache-2.0
#pragma once
// How far a frame has come, read by a display on another thread (`rvr render` and `rvr
// compare` show it on a terminal, app/render_progress_display.h). A renderer counts coarse
// units of its frame, a tile of the image or a batch of triangles, never a sample: one relaxed
// atomic add per unit, on a cache line of the worker's own, so that counting costs nothing
// measurable beside the unit's work. RenderSettings::progress is null unless someone watches,
// and then nothing is counted at all.
#include <atomic>
#include <cstdint>

namespace rvr {

enum class ProgressUnit { None, Tiles, Triangles };

class RenderProgress {
 public:
  struct Snapshot {
    ProgressUnit unit = ProgressUnit::None;
    uint64_t done = 0;
    uint64_t total = 0;  // 0: not known in advance
  };

  // A frame's work begins: `total` units of `unit` (0: not known). The renderer calls it on
  // its calling thread, before its workers start; the display, between frames.
  void begin(ProgressUnit unit, uint64_t total) {
    for (Slot& slot : slots_) slot.done.store(0, std::memory_order_relaxed);
    total_.store(total, std::memory_order_relaxed);
    unit_.store(unit, std::memory_order_relaxed);
  }
  // `units` more done by `worker` (any index: workers beyond kSlots share a slot, still exact).
  void add(int worker, uint64_t units) {
    slots_[unsigned(worker) % kSlots].done.fetch_add(units, std::memory_order_relaxed);
  }
  // What is done so far; exact once the workers have joined, approximate while they run.
  Snapshot snapshot() const {
    Snapshot s{unit_.load(std::memory_order_relaxed), 0, total_.load(std::memory_order_relaxed)};
    for (const Slot& slot : slots_) s.done += slot.done.load(std::memory_order_relaxed);
    return s;
  }

 private:
  static constexpr unsigned kSlots = 64;
  struct alignas(64) Slot {
    std::atomic<uint64_t> done{0};
  };
  Slot slots_[kSlots];
  std::atomic<ProgressUnit> unit_{ProgressUnit::None};
  std::atomic<uint64_t> total_{0};
};

// The calls a renderer makes, doing nothing when no one watches (progress is null).
inline void begin_progress(RenderProgress* progress, ProgressUnit unit, uint64_t total) {
  if (progress) progress->begin(unit, total);
}
inline void count_progress(RenderProgress* progress, int worker, uint64_t units) {
  if (progress) progress->add(worker, units);
}

}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
#pragma once
// Renderers allocate and free scratch and bins of several MB per frame. glibc hands blocks
// that large back to the kernel when they are freed and faults them in again on the next
// frame; on a VM those page faults can cost more than the rendering itself (raster:tiled's
// bins for a large mesh: bench/raster/README.md has the figures). A renderer in
// an interactive loop keeps such memory, so whatever draws frame after frame to time them (the
// benchmarks, `rvr render --repeat`) keeps freed memory in the heap and times the rendering.
// The first frame still pays; child processes started to measure peak RSS start fresh.
#include <malloc.h>

namespace rvr {

// Whether glibc took both settings.
inline bool keep_freed_memory_in_heap() {
  // Blocks of any size a renderer frees from the heap, not mmap, and the heap never trimmed.
  const bool mmap_set = mallopt(M_MMAP_THRESHOLD, 1 << 30) == 1;
  const bool trim_set = mallopt(M_TRIM_THRESHOLD, 1 << 30) == 1;
  return mmap_set && trim_set;
}

}  // namespace rvr

#pragma once
// The benchmarks draw frame after frame into one Frame (Renderer::render_into), but renderers
// still allocate and free scratch and bins of several MB per frame. glibc hands blocks that
// large back to the kernel when they are freed and faults them in again on the next frame; in
// this VM those page faults cost more than the rendering. A renderer in an interactive loop
// keeps such memory, so the benchmarks keep freed memory in the heap and time the rendering.
// (Child processes started to measure peak RSS start fresh, unaffected.)
#include <malloc.h>

namespace rvr::bench {

inline void keep_freed_memory_in_heap() {
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace rvr::bench

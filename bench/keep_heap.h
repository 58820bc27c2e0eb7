#pragma once
// Every render allocates its Frame (about 40 MB at 1920x1080). glibc hands blocks that large
// back to the kernel when they are freed and faults them in again on the next frame; in this
// VM those page faults cost more than the rendering. A renderer in an interactive loop
// reuses its framebuffer, so the benchmarks keep freed memory in the heap and time the
// rendering. (Child processes started to measure peak RSS start fresh, unaffected.)
#include <malloc.h>

namespace rvr::bench {

inline void keep_freed_memory_in_heap() {
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace rvr::bench

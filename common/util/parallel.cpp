// SPDX-License-Identifier: Apache-2.0
#include "common/util/parallel.h"

#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <algorithm>

namespace rvr {

int hardware_thread_count() { return std::max(1, tbb::info::default_concurrency()); }

int resolve_thread_count(int requested) {
  return requested > 0 ? requested : hardware_thread_count();
}

void run_with_threads(int threads, const std::function<void()>& fn) {
  threads = resolve_thread_count(threads);
  if (threads == 1) {
    // An arena of one still lets TBB use the calling thread only.
    tbb::task_arena arena(1, 1);
    arena.execute(fn);
    return;
  }
  tbb::task_arena arena(threads);
  arena.execute(fn);
}

}  // namespace rvr

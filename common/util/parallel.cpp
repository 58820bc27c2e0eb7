// SPDX-License-Identifier: Apache-2.0
#include "common/util/parallel.h"

#include <tbb/task_arena.h>

#include <thread>

namespace rvr {

int resolve_thread_count(int requested) {
  if (requested > 0) return requested;
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : int(n);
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

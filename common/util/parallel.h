// SPDX-License-Identifier: Apache-2.0
#pragma once
// Work on an exact number of threads, with TBB: the renderers' thread count is a setting, and
// determinism is checked across thread counts, so no code may leave it to TBB's default.
#include <functional>

namespace rvr {

// The threads TBB runs at once here: the cores, or fewer under an affinity mask or a
// cgroup's CPU limit. An arena of more gets no more workers (TBB says so on stderr).
int hardware_thread_count();
int resolve_thread_count(int requested);  // 0 -> hardware_thread_count()

// Runs fn inside a TBB arena of exactly `threads` threads (for code that uses TBB itself,
// such as Embree's BVH build).
void run_with_threads(int threads, const std::function<void()>& fn);

}  // namespace rvr

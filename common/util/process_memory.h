// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the operating system says this process holds, beside the memory ledger's own
// bookkeeping (common/render/stats.h): the ledger counts what the renderers allocate, this counts
// everything resident (libraries, allocator slack, the runtime).
#include <cstdint>

namespace rvr {

// The peak resident set of this process's address space since it was executed: Linux's
// VmHWM in /proc/self/status, in bytes; -1 where that cannot be read. Unlike getrusage's
// ru_maxrss it does not include the parent's resident set at fork (Linux carries the
// pre-exec high-water mark into ru_maxrss), so a small child of a large process reads its
// own size.
int64_t process_peak_rss_bytes();

// Wall-clock seconds since this process was started (exec), from /proc/self/stat's start time
// and /proc/uptime, at the kernel's clock-tick resolution (10 ms); -1 where unreadable. At
// the top of main it is what starting took: the loader mapping and relocating the shared
// libraries, and their static constructors.
double seconds_since_process_start();

// The CPU time this process has used so far, user and system, of every thread (getrusage).
double process_cpu_seconds();

}  // namespace rvr

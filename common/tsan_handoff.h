#pragma once
// Happens-before edges for ThreadSanitizer where TBB hands work between threads.
// Debian's libtbb is not built with TSan, so TSan sees neither a task pass from the thread
// that spawns it to the thread that runs it, nor the wait that joins it: without these marks
// every write before a parallel call that a task reads, and every task's write that the
// caller reads after it, is reported as a race. Each parallel call site marks its edges, one
// line each:
//   tsan_fork();             the caller, just before tbb::parallel_for (task_group::run, ...)
//   const TsanTask task;     the first line of each task body (ends it when it goes out of scope)
//   tsan_join();             the caller, just after the call returns (task_group::wait)
// Tasks acquire what callers released before forking and callers acquire what tasks released
// when they ended, through two program-wide sync objects; tasks never acquire what other tasks
// released, so a race between two tasks of one call is still reported. What remains inside
// TBB's own code (its task objects, built on one thread and run on another) is suppressed in
// scripts/tsan.supp. Outside a TSan build these compile to nothing.
#if defined(__SANITIZE_THREAD__)
#define RVR_THREAD_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define RVR_THREAD_SANITIZER 1
#endif
#endif

#ifdef RVR_THREAD_SANITIZER
#include <sanitizer/tsan_interface.h>
#endif

namespace rvr {

#ifdef RVR_THREAD_SANITIZER
namespace tsan_detail {
inline char fork_edge;  // released by callers, acquired by tasks
inline char join_edge;  // released by tasks, acquired by callers
}  // namespace tsan_detail

inline void tsan_fork() { __tsan_release(&tsan_detail::fork_edge); }
inline void tsan_join() { __tsan_acquire(&tsan_detail::join_edge); }

class TsanTask {
 public:
  TsanTask() { __tsan_acquire(&tsan_detail::fork_edge); }
  ~TsanTask() { __tsan_release(&tsan_detail::join_edge); }
  TsanTask(const TsanTask&) = delete;
  TsanTask& operator=(const TsanTask&) = delete;
};
#else
inline void tsan_fork() {}
inline void tsan_join() {}

class TsanTask {
 public:
  // not trivial, so that `const TsanTask task;` is no unused variable
  TsanTask() {}
  ~TsanTask() {}
  TsanTask(const TsanTask&) = delete;
  TsanTask& operator=(const TsanTask&) = delete;
};
#endif

}  // namespace rvr

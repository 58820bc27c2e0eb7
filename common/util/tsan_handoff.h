// SPDX-License-Identifier: Apache-2.0
#pragma once
// Happens-before edges for ThreadSanitizer where TBB hands work between threads.
// Debian's libtbb is not built with TSan, so TSan sees neither a task pass from the thread
// that spawns it to the thread that runs it, nor the wait that joins it: without these marks
// every write before a parallel call that a task reads, and every task's write that the
// caller reads after it, is reported as a race. Each parallel call site marks its edges:
//   tsan_fork();              the caller, just before tbb::parallel_for (task_group::run, ...)
//   tsan_task([&](...) {...}) the task body, wrapped
//   tsan_join();              the caller, just after the call returns (task_group::wait)
// Tasks acquire what callers released before forking and callers acquire what tasks released
// when they ended, through two program-wide sync objects; tasks never acquire what other tasks
// released, so a race between two tasks of one call is still reported.
//
// TBB copies the body and splits the range on whichever thread splits the work, after the
// caller's fork, and hands the copies on inside libtbb. So a wrapped body reads its own copy
// and its arguments (the range, a reduction's partial results) with reads ignored, into locals,
// and runs on those: everything else it reads is checked. What remains inside TBB's own code
// (its task objects) is suppressed in scripts/tsan.supp. Outside a TSan build the wrapper
// calls the body directly and the marks compile to nothing.
#include <tuple>
#include <type_traits>
#include <utility>

#if defined(__SANITIZE_THREAD__)
#define RVR_THREAD_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define RVR_THREAD_SANITIZER 1
#endif
#endif

#ifdef RVR_THREAD_SANITIZER
#include <sanitizer/tsan_interface.h>
// the TSan runtime's dynamic annotations (no public header declares them)
extern "C" void AnnotateIgnoreReadsBegin(const char* file, int line);
extern "C" void AnnotateIgnoreReadsEnd(const char* file, int line);
#endif

namespace rvr {

#ifdef RVR_THREAD_SANITIZER
namespace tsan_detail {
inline char fork_edge;  // released by callers, acquired by tasks
inline char join_edge;  // released by tasks, acquired by callers

// acquires the callers' edge on construction, releases the tasks' edge on destruction
class Task {
 public:
  Task() { __tsan_acquire(&fork_edge); }
  ~Task() { __tsan_release(&join_edge); }
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;
};
}  // namespace tsan_detail

inline void tsan_fork() { __tsan_release(&tsan_detail::fork_edge); }
inline void tsan_join() { __tsan_acquire(&tsan_detail::join_edge); }
#else
inline void tsan_fork() {}
inline void tsan_join() {}
#endif

// A callback that a library not built with TSan (Embree) runs on threads of its own: its
// first line, `const TsanForeignTask task;`, marks it as a task of the call that the caller
// brackets with tsan_fork() and tsan_join().
class TsanForeignTask {
 public:
#ifdef RVR_THREAD_SANITIZER
  TsanForeignTask() = default;
#else
  // Not trivial, so that `const TsanForeignTask task;` is no unused variable.
  TsanForeignTask() {}   // NOLINT(modernize-use-equals-default): must not be trivial
  ~TsanForeignTask() {}  // NOLINT(modernize-use-equals-default): must not be trivial
#endif
  TsanForeignTask(const TsanForeignTask&) = delete;
  TsanForeignTask& operator=(const TsanForeignTask&) = delete;

#ifdef RVR_THREAD_SANITIZER
 private:
  tsan_detail::Task task_;
#endif
};

template <class Body>
class TsanTaskBody {
 public:
  explicit TsanTaskBody(Body body) : body_(std::move(body)) {}

  template <class... Args>
  decltype(auto) operator()(Args&&... args) const {
#ifdef RVR_THREAD_SANITIZER
    const tsan_detail::Task task;
    AnnotateIgnoreReadsBegin(__FILE__, __LINE__);
    const Body body = body_;
    std::tuple<std::decay_t<Args>...> copies(args...);
    AnnotateIgnoreReadsEnd(__FILE__, __LINE__);
    return std::apply(body, std::move(copies));
#else
    return body_(std::forward<Args>(args)...);
#endif
  }

 private:
  Body body_;
};

// A task body for tbb::parallel_for, parallel_reduce or task_group::run, marked as above.
template <class Body>
TsanTaskBody<Body> tsan_task(Body body) {
  return TsanTaskBody<Body>(std::move(body));
}

}  // namespace rvr

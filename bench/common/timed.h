// SPDX-License-Identifier: Apache-2.0
#pragma once
// How every frame benchmark reports: milliseconds of wall-clock time (threads run beside the
// timing thread), with the process's CPU time beside it to show how busy the threads were.
//
// RVR_BENCH_ITERATIONS=N fixes every such benchmark's iteration count (over any MinTime), for
// instruction counts that do not depend on the clock: the difference of two runs under
// `valgrind --tool=cachegrind --cache-sim=no` at N = 1 and N = 3 is two frames' instructions.
#include <benchmark/benchmark.h>

#include <cstdlib>

namespace rvr::bench {

// min_time: seconds of repetitions at the least (0: Google Benchmark's default).
inline benchmark::internal::Benchmark* timed_in_ms(benchmark::internal::Benchmark* b,
                                                   double min_time = 0.0) {
  b->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
  if (const char* n = std::getenv("RVR_BENCH_ITERATIONS"))
    b->Iterations(std::atoll(n));
  else if (min_time > 0.0)
    b->MinTime(min_time);
  return b;
}

}  // namespace rvr::bench

// SPDX-License-Identifier: Apache-2.0
// process_peak_rss_bytes: the high-water mark the streaming benchmark reads from `rvr render
// --stats` (a child's own, without its parent's resident set).
#include <gtest/gtest.h>
#include <sys/mman.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include "common/util/process_memory.h"

namespace rvr {
namespace {

TEST(ProcessMemory, PeakResidentSetCountsPagesThisProcessTouches) {
  const int64_t before = process_peak_rss_bytes();
  ASSERT_GT(before, 0) << "VmHWM unreadable";
  // More than the peak so far, so that the peak must rise whatever was resident before.
  constexpr int64_t kMargin = int64_t(64) << 20;
  const size_t bytes = size_t(before + kMargin);
  void* pages = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  ASSERT_NE(pages, MAP_FAILED);
  std::memset(pages, 1, bytes);  // every page resident at once
  const int64_t after = process_peak_rss_bytes();
  munmap(pages, bytes);
  EXPECT_GE(after, int64_t(bytes)) << "the touched pages were resident together";
  EXPECT_GE(after, before + kMargin);
  EXPECT_GE(process_peak_rss_bytes(), int64_t(bytes))
      << "a high-water mark (not the resident set now) does not fall when the pages go";
}

TEST(ProcessStart, SecondsSinceTheStartGrowWithTheWallClock) {
  const double first = seconds_since_process_start();
  ASSERT_GE(first, 0.0) << "/proc/self/stat or /proc/uptime unreadable";
  EXPECT_LT(first, 3600.0) << "this test process started within the hour";
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  const double second = seconds_since_process_start();
  // Clock ticks of 10 ms on both readings: 150 ms less two ticks at least.
  EXPECT_GE(second - first, 0.12);
  EXPECT_LT(second - first, 10.0);
}

TEST(ProcessCpu, CountsTheCpuThisProcessSpendsAndNotItsSleep) {
  const double start = process_cpu_seconds();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const double after_sleep = process_cpu_seconds();
  EXPECT_LT(after_sleep - start, 0.1) << "sleeping costs (almost) no CPU";
  // Spin until 50 ms of CPU have passed; would never end if the clock did not count it.
  volatile double sink = 0.0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (process_cpu_seconds() - after_sleep < 0.05 && std::chrono::steady_clock::now() < deadline)
    for (int i = 0; i < 100000; ++i) sink = sink + std::sqrt(double(i));
  EXPECT_GE(process_cpu_seconds() - after_sleep, 0.05);
}

}  // namespace
}  // namespace rvr

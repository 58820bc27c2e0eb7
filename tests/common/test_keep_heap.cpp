// SPDX-License-Identifier: Apache-2.0
// keep_freed_memory_in_heap: what the benchmarks and `rvr render --repeat` rely on so that a
// frame's freed bins and scratch are not faulted in again by the next frame.
#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdlib>
#include <cstring>

#include "common/util/keep_heap.h"

namespace rvr {
namespace {

TEST(KeepHeap, FreedBlocksOfSeveralMegabytesStayInTheProcess) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer's allocator ignores mallopt";
#else
  ASSERT_TRUE(keep_freed_memory_in_heap()) << "glibc refused a setting";
  constexpr size_t kBlock = size_t(16) << 20;  // above glibc's default mmap threshold (128 KiB)
  const size_t mapped_before = mallinfo2().hblkhd;
  void* block = std::malloc(kBlock);
  ASSERT_NE(block, nullptr);
  std::memset(block, 1, kBlock);
  EXPECT_EQ(mallinfo2().hblkhd, mapped_before) << "the block was mmapped, so freeing unmaps it";
  std::free(block);
  EXPECT_GE(mallinfo2().fordblks, kBlock)
      << "the heap was trimmed: the block went back to the kernel";
#endif
}

}  // namespace
}  // namespace rvr

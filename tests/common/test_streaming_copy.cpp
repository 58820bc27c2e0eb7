// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <numeric>
#include <vector>

#include "common/frame/frame.h"
#include "common/util/streaming_copy.h"

namespace rvr {
namespace {

// streaming_copy takes non-temporal stores for line-aligned whole lines and memcpy otherwise:
// either way the destination must end up byte for byte the source, and nothing around it may
// change.
TEST(StreamingCopy, CopiesExactlyTheBytesAskedForAlignedOrNot) {
  alignas(64) unsigned char dst[1024];
  std::vector<unsigned char> src(1024);
  std::iota(src.begin(), src.end(), static_cast<unsigned char>(1));
  const size_t offsets[] = {0, 4, 12, 64};         // line-aligned and not
  const size_t lengths[] = {0, 12, 64, 192, 200};  // whole lines and not
  for (const size_t offset : offsets)
    for (const size_t length : lengths) {
      SCOPED_TRACE(testing::Message() << "offset " << offset << ", " << length << " bytes");
      std::memset(dst, 0xEE, sizeof dst);
      streaming_copy(dst + offset, src.data() + 3, length);
      streaming_copy_fence();
      EXPECT_EQ(std::memcmp(dst + offset, src.data() + 3, length), 0);
      for (size_t i = 0; i < sizeof dst; ++i) {
        if (i >= offset && i < offset + length) continue;
        ASSERT_EQ(dst[i], 0xEE) << "byte " << i;
      }
    }
}

// Rows of a frame whose width is a multiple of 16 start on a cache line only if its buffers do.
TEST(StreamingCopy, FrameBuffersStartOnACacheLine) {
  const Frame frame = Frame::allocate(32, 8, 4, glm::vec3(0.0f), true, nullptr);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(frame.color.data()) % kCacheLine, 0u);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(frame.depth.data()) % kCacheLine, 0u);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(frame.triangle.data()) % kCacheLine, 0u);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(frame.cost.data()) % kCacheLine, 0u);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(&frame.color[frame.index(16, 3)]) % kCacheLine, 0u);
}

}  // namespace
}  // namespace rvr

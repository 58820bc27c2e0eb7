// SPDX-License-Identifier: Apache-2.0
#pragma once
// Copies into memory that is written once and not read again soon (a finished tile of a frame)
// with non-temporal stores: they go to memory without first fetching each cache line they fill
// (a normal store's read for ownership), which halves the traffic of writing a large frame
// (bench/raycast/README.md has the measurement).
#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__AVX512F__) || defined(__SSE2__)
#include <immintrin.h>
#endif

namespace rvr {

// Non-temporal stores fill whole cache lines, so they are used only where dst is aligned to a
// line and bytes is a whole number of lines; anything else is a memcpy.
inline constexpr size_t kCacheLine = 64;

inline void streaming_copy(void* dst, const void* src, size_t bytes) {
#if defined(__AVX512F__) || defined(__SSE2__)
  if (reinterpret_cast<uintptr_t>(dst) % kCacheLine == 0 && bytes % kCacheLine == 0) {
    auto* d = static_cast<char*>(dst);
    const auto* s = static_cast<const char*>(src);
    for (size_t i = 0; i < bytes; i += kCacheLine) {
#if defined(__AVX512F__)
      _mm512_stream_si512(reinterpret_cast<__m512i*>(d + i),
                          _mm512_loadu_si512(reinterpret_cast<const void*>(s + i)));
#else
      for (size_t q = 0; q < kCacheLine; q += 16)
        _mm_stream_si128(reinterpret_cast<__m128i*>(d + i + q),
                         _mm_loadu_si128(reinterpret_cast<const __m128i*>(s + i + q)));
#endif
    }
    return;
  }
#endif
  std::memcpy(dst, src, bytes);
}

// Non-temporal stores are not ordered with other stores: this makes them visible before
// anything stored after it (call it before another thread may read what was copied).
inline void streaming_copy_fence() {
#if defined(__AVX512F__) || defined(__SSE2__)
  _mm_sfence();
#endif
}

}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
#pragma once
// The vector types of raster:tiled, in one place: GCC/Clang vector extensions, eight lanes
// each. With AVX-512 (or AVX for the 32-bit ones) a vector is one register; without, the
// compiler splits it into narrower registers or scalars, with the same results.
#include <cstdint>

#if defined(__AVX512F__) && defined(__AVX512DQ__)
#include <immintrin.h>
#endif

namespace rvr::raster::tiled {

inline constexpr int kLanes = 8;

using I64x8 = int64_t __attribute__((vector_size(64)));  // edge values (raster/fixed_point.h)
using I32x8 = int32_t __attribute__((vector_size(32)));  // snapped coordinates, outcodes
using F32x8 = float __attribute__((vector_size(32)));    // clip space, 1 / w, depth
using F64x8 = double __attribute__((vector_size(64)));

// float(v[l]) in every lane, rounded as the scalar conversion rounds, for |v[l]| < 2^51 (edge
// values are below 2^49: raster/fixed_point.h). AVX2 has no vector conversion from int64, so
// the compiler would convert lane by lane; instead each value becomes a double exactly (added
// to 1.5 * 2^52 in the integer bits, whose low bits it then is, and 1.5 * 2^52 subtracted
// back), and the one rounding is the double's to float.
inline F32x8 exact_float_lanes(const I64x8& v) {
  constexpr int64_t kMagicBits = 0x4338000000000000;  // the bits of 1.5 * 2^52
  constexpr double kMagic = 6755399441055744.0;       // 1.5 * 2^52
  const F64x8 exact = __builtin_bit_cast(F64x8, v + kMagicBits) - kMagic;
  return __builtin_convertvector(exact, F32x8);
}

// Bit l set where lane l is negative (its sign bit).
inline unsigned negative_lanes(const I64x8& v) {
#if defined(__AVX512F__) && defined(__AVX512DQ__)
  return _mm512_movepi64_mask(__m512i(v));
#else
  unsigned bits = 0;
  for (int l = 0; l < kLanes; ++l) bits |= unsigned(v[l] < 0) << l;
  return bits;
#endif
}

}  // namespace rvr::raster::tiled

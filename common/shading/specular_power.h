// SPDX-License-Identifier: Apache-2.0
#pragma once
// x^n for the specular term of Blinn-Phong (x = n.h in (0, 1], n >= 0, the material's Ns),
// written so that a loop over SIMD lanes vectorises, where std::pow is a libm call per lane.
// shade() and ShadeBatch both call it, so the two still get the same bits
// (common/shading/shading_steps.h).
//
// x^n = 2^(n log2 x):
//   log2 x: x = m 2^e with m in [sqrt(1/2), sqrt(2)), log2 m = 2 atanh(s) / ln 2 with
//           s = (m - 1) / (m + 1), |s| <= 0.172, by its series to s^9 (error < 2e-9);
//   2^y:    y = i + f with i the nearest integer and |f| <= 1/2, 2^f by its Taylor series
//           in f ln 2 to degree 7 (error < 6e-9), 2^i put into the exponent bits.
// So within a few float steps of std::pow where n log2 x is small, and within 2e-7 relative
// for n up to 10^4 (tests/common/test_specular_power.cpp); below 2^-126 (no colour can show
// it) the result stays 2^-126, so the exponent bits never underflow.
#include <algorithm>
#include <bit>
#include <cstdint>

namespace rvr {

inline float specular_power(float x, float n) {
  // e and m: subtracting sqrt(1/2)'s bits moves the exponent's boundary from 1 to sqrt(1/2)
  constexpr uint32_t kSqrtHalfBits = 0x3f3504f3u;
  const uint32_t bits = std::bit_cast<uint32_t>(x);
  const int32_t e = int32_t(bits - kSqrtHalfBits) >> 23;
  const float m = std::bit_cast<float>(bits - (uint32_t(e) << 23));
  const float s = (m - 1.0f) / (m + 1.0f), s2 = s * s;
  constexpr float k = 2.8853900817779268f;  // 2 / ln 2
  const float series =
      1.0f + s2 * (1.0f / 3.0f + s2 * (1.0f / 5.0f + s2 * (1.0f / 7.0f + s2 * (1.0f / 9.0f))));
  const float log2_x = float(e) + k * s * series;

  const float y = std::clamp(n * log2_x, -126.0f, 127.0f);
  constexpr float kRound = 12582912.0f;  // 1.5 * 2^23: adding it rounds |y| < 2^22 to an integer
  const float i = (y + kRound) - kRound;
  const float t = (y - i) * 0.69314718055994531f;  // f ln 2, |t| <= 0.347
  const float exp_t =
      1.0f +
      t * (1.0f + t * (1.0f / 2.0f +
                       t * (1.0f / 6.0f + t * (1.0f / 24.0f +
                                               t * (1.0f / 120.0f +
                                                    t * (1.0f / 720.0f + t * (1.0f / 5040.0f)))))));
  const float two_i = std::bit_cast<float>(uint32_t(int32_t(i) + 127) << 23);
  return exp_t * two_i;
}

}  // namespace rvr

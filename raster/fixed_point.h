// SPDX-License-Identifier: Apache-2.0
#pragma once
// Raster-space fixed point: every vertex is snapped to 1/256 pixel before setup, so edge
// functions are evaluated exactly, in integers, and every traversal variant decides coverage
// identically (the basis of their bit-identical output).
//
// Ranges and widths (why nothing overflows):
//   - The clipper keeps every vertex inside the guard band: raster x in [-kGuardBandPixels,
//     width + kGuardBandPixels], likewise y. With width, height <= kMaxImageSide = 16384 and
//     kGuardBandPixels = 8192, |raster coordinate| <= 24576 < 2^15 pixels, and the snap clamps
//     to kMaxCoordinatePixels = 2^15 as a safety net. In fixed point: |x|, |y| < 2^23 (int32).
//   - Sample positions lie on the screen: 0 <= p < 2^14 pixels = 2^22 fixed units.
//   - Edge coefficients a = y_a - y_b, b = x_b - x_a: |a|, |b| < 2^24 (int32 would do).
//     c = x_a * y_b - y_a * x_b: |c| < 2^47.
//   - e(p) = a * p.x + b * p.y + c: |e| < 2^24 * 2^22 * 2 + 2^47 < 2^49, and twice the triangle
//     area is below 2^49 too: int64 with 14 bits to spare. Stepping one pixel adds a * 256
//     (< 2^32), so incremental evaluation stays exact in int64 as well.
//   - A 32-bit fast path (llvmpipe's) would need |e| < 2^31, i.e. triangles and tiles within
//     about 2^7 pixels; we keep one 64-bit path so that all variants share one code path.
// Sample offsets are multiples of 1/16 pixel (common/view/samples.h): 16 fixed units, exact.
#include <cmath>
#include <cstdint>

namespace rvr::raster {

inline constexpr int kSubpixelBits = 8;
inline constexpr int32_t kSubpixelScale = 1 << kSubpixelBits;  // fixed units per pixel
inline constexpr float kGuardBandPixels = 8192.0f;             // beyond each screen edge
inline constexpr float kMaxCoordinatePixels = 32768.0f;        // clamp of last resort

// A raster coordinate (pixels) in fixed units, clamped, before rounding (exact: a power of 2).
inline float to_fixed_units(float raster) {
  // (comparisons, not fmin/fmax: those are library calls without -ffast-math)
  const float clamped = raster < -kMaxCoordinatePixels  ? -kMaxCoordinatePixels
                        : raster > kMaxCoordinatePixels ? kMaxCoordinatePixels
                                                        : raster;
  return clamped * float(kSubpixelScale);
}

// Round-to-nearest snap of a raster coordinate (pixels) to fixed point.
inline int32_t snap(float raster) { return int32_t(std::lrint(to_fixed_units(raster))); }

// What the snap rounded off, in 1/kResidualScale fixed units: the unsnapped vertex is at
// snapped + residual / kResidualScale, to 1/2^16 pixel. Coverage uses the snapped vertex
// alone; depth and attributes are interpolated on the unsnapped one (raster/unsnapped.h).
// |rounded off| <= 1/2 fixed unit, so |residual| <= 127: an int8. (The difference is exact
// in float; a NaN coordinate, snapped to 0, gives 0.)
inline constexpr float kResidualScale = 254.0f;
inline int8_t snap_residual(float raster, int32_t snapped) {
  return int8_t(std::lrint((to_fixed_units(raster) - float(snapped)) * kResidualScale));
}

// Floor and ceiling of a / b for b > 0, for negative a too (C++ division truncates).
inline int64_t floor_div(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
inline int64_t ceil_div(int64_t a, int64_t b) { return a >= 0 ? (a + b - 1) / b : -((-a) / b); }

}  // namespace rvr::raster

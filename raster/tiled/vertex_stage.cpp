// SPDX-License-Identifier: Apache-2.0
#include "raster/tiled/vertex_stage.h"

#include <cmath>

#if defined(__AVX__)
#include <immintrin.h>
#endif

#include "raster/tiled/simd.h"

namespace rvr::raster::tiled {

ProjectedVertex project_vertex(const FrontEnd& f, glm::vec3 world) {
  ProjectedVertex v;
  const glm::vec4 clip = f.clip_from_world * glm::vec4(world, 1.0f);
  v.outcode = uint16_t(outcode(f.planes, clip));
  // Only meaningful when the vertex needs no clipping (then w >= near > 0); otherwise the
  // triangle takes the clipper, which starts again from the world positions.
  v.inv_w = 1.0f / clip.w;
  const glm::vec2 raster = f.camera->raster_from_ndc(glm::vec2(clip.x * v.inv_w, clip.y * v.inv_w));
  v.x = snap(raster.x);
  v.y = snap(raster.y);
  v.residual_x = snap_residual(raster.x, v.x);
  v.residual_y = snap_residual(raster.y, v.y);
  return v;
}

namespace {

// Round to nearest (lrint's rounding), lane by lane; a NaN gives 0, as the scalar path's
// 64-bit lrint truncated to 32 bits (or to 8) does.
void round_lanes(const F32x8& value, I32x8& rounded) {
#if defined(__AVX__)
  // rounds by MXCSR, to nearest as lrint does; NaN lanes come out as INT32_MIN: zero them
  const I32x8 converted = I32x8(_mm256_cvtps_epi32(__m256(value)));
  rounded = value == value ? converted : I32x8{};
#else
  for (int l = 0; l < kLanes; ++l) rounded[l] = int32_t(std::lrint(value[l]));
#endif
}

// raster/fixed_point.h's snap and snap_residual, lane by lane: clamp, scale, round; then
// what the rounding took off, scaled and rounded.
// (By reference: a 32-byte vector passed or returned by value changes the ABI without AVX.)
void snap_lanes(const F32x8& raster, I32x8& fixed, I32x8& residual) {
  const float limit = kMaxCoordinatePixels;
  const F32x8 clamped = raster < -limit  ? F32x8{} - limit
                        : raster > limit ? F32x8{} + limit
                                         : raster;
  const F32x8 scaled = clamped * float(kSubpixelScale);
  round_lanes(scaled, fixed);
  round_lanes((scaled - __builtin_convertvector(fixed, F32x8)) * kResidualScale, residual);
}

}  // namespace

void project_vertices(const FrontEnd& f, const glm::vec3* world, size_t count,
                      ProjectedVertex* out) {
  const glm::mat4& m = f.clip_from_world;
  const float width = float(f.camera->width()), height = float(f.camera->height());
  size_t v = 0;
  for (; v + kLanes <= count; v += kLanes) {
    F32x8 x, y, z;
    for (int l = 0; l < kLanes; ++l) {
      x[l] = world[v + l].x;
      y[l] = world[v + l].y;
      z[l] = world[v + l].z;
    }
    // glm's mat4 * vec4(world, 1): (m0 x + m1 y) + (m2 z + m3 * 1), column by column
    F32x8 clip[4];
    for (int r = 0; r < 4; ++r) clip[r] = (m[0][r] * x + m[1][r] * y) + (m[2][r] * z + m[3][r]);
    const F32x8 &cx = clip[0], &cy = clip[1], &cw = clip[3];
    const I32x8 code = outcode_of(f.planes, cx, cy, cw);
    const F32x8 inv_w = 1.0f / cw;
    I32x8 sx, sy, rx, ry;
    snap_lanes(Camera::raster_x_from_ndc(cx * inv_w, width), sx, rx);
    snap_lanes(Camera::raster_y_from_ndc(cy * inv_w, height), sy, ry);
    for (int l = 0; l < kLanes; ++l)
      out[v + l] =
          ProjectedVertex{sx[l], sy[l], inv_w[l], uint16_t(code[l]), int8_t(rx[l]), int8_t(ry[l])};
  }
  for (; v < count; ++v) out[v] = project_vertex(f, world[v]);
}

}  // namespace rvr::raster::tiled

// SPDX-License-Identifier: Apache-2.0
#pragma once
// Clipping in homogeneous clip space (Sutherland & Hodgman, "Reentrant polygon clipping",
// CACM 1974; Blinn & Newell, "Clipping using homogeneous coordinates", SIGGRAPH 1978).
//
//  - Near and far are clipped exactly. With OpenGL's perspective matrix the near plane z = -w
//    is the plane w = near and the far plane z = w is w = far (w_clip is the view depth), so we
//    use the distances w - near and far - w, which do not suffer z's cancellation, and put the
//    cut vertices exactly on the plane. Clipping at w = near also removes everything behind
//    the eye and every triangle that straddles w = 0, before any division by w.
//  - x and y go through a guard band (common: raster/fixed_point.h): only triangles that leave
//    the band kGuardBandPixels beyond the screen are clipped in x and y; the rest are left to
//    the bounding box and edge functions, which discard off-screen samples for free.
//  - A triangle entirely outside one plane of the view frustum is culled without clipping.
// Attributes: each vertex carries its barycentrics (b1, b2) with respect to the ORIGINAL
// triangle, interpolated linearly in clip space (where they are linear), so a hit on a
// clipped piece names the original triangle's barycentrics.
#include <glm/glm.hpp>

namespace rvr::raster {

struct ClipVertex {
  glm::vec4 clip;  // clip-space position (w = view depth)
  glm::vec2 bary;  // (b1, b2) with respect to the original triangle
};

// Three input vertices, one new vertex per clip plane (near, far, four guard-band planes).
inline constexpr int kMaxClipVertices = 3 + 6;
inline constexpr int kMaxClipTriangles = kMaxClipVertices - 2;

struct ClipPlanes {
  float near, far;         // view depths of the planes
  float guard_x, guard_y;  // guard band half extent in NDC (> 1): |x| <= guard_x * w
};

enum class ClipResult { Inside, Culled, Clipped };

// Outcode bits: 0-5 set when outside near, far or a guard-band side (these are clipped);
// 8-11 when outside a side of the view frustum (trivial reject only).
inline constexpr unsigned kClipPlaneBits = 0x3Fu;

// One bit of an outcode: for a float comparison (a bool) a bit, for a comparison of vectors
// of floats (lanes of -1 or 0) that bit in every lane where it holds.
inline unsigned outcode_bit(bool outside, int bit) { return unsigned(outside) << bit; }
template <class LaneMask>
LaneMask outcode_bit(LaneMask outside, int bit) {
  return outside & (1 << bit);
}

// The outcode of a clip-space point (x, y, w); F is float, or a vector of floats in SIMD
// lanes (raster:tiled's vertex stage), which then gets every lane's scalar bits. The planes
// are tested as distances (w - near, guard * w + x, ...), never as divisions by w.
template <class F>
auto outcode_of(const ClipPlanes& planes, F x, F y, F w) {
  const F gx = planes.guard_x * w, gy = planes.guard_y * w;
  return outcode_bit(w - planes.near < 0.0f, 0) | outcode_bit(planes.far - w < 0.0f, 1) |
         outcode_bit(gx + x < 0.0f, 2) | outcode_bit(gx - x < 0.0f, 3) |
         outcode_bit(gy + y < 0.0f, 4) | outcode_bit(gy - y < 0.0f, 5) |
         outcode_bit(w + x < 0.0f, 8) | outcode_bit(w - x < 0.0f, 9) |
         outcode_bit(w + y < 0.0f, 10) | outcode_bit(w - y < 0.0f, 11);
}
inline unsigned outcode(const ClipPlanes& planes, const glm::vec4& c) {
  return outcode_of(planes, c.x, c.y, c.w);
}

// Clips triangle (a, b, c) into `polygon` (a convex polygon, vertex_count vertices, in the
// input's winding). Inside: polygon is the input unchanged; Culled: nothing remains.
ClipResult clip_triangle(const ClipPlanes& planes, const glm::vec4 clip[3],
                         ClipVertex polygon[kMaxClipVertices], int& vertex_count);

}  // namespace rvr::raster

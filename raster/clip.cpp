// SPDX-License-Identifier: Apache-2.0
#include "raster/clip.h"

#include <cassert>
#include <utility>

namespace rvr::raster {

namespace {

// The planes as signed distances: >= 0 inside: near, far, then the guard band's sides, in
// the order of the outcode bits (clip.h).
enum Plane { kNear, kFar, kGuardLeft, kGuardRight, kGuardBottom, kGuardTop, kPlaneCount };

float distance(const ClipPlanes& planes, int plane, const glm::vec4& c) {
  switch (plane) {
    case kNear: return c.w - planes.near;
    case kFar: return planes.far - c.w;
    case kGuardLeft: return planes.guard_x * c.w + c.x;
    case kGuardRight: return planes.guard_x * c.w - c.x;
    case kGuardBottom: return planes.guard_y * c.w + c.y;
    default: return planes.guard_y * c.w - c.y;
  }
}

// One Sutherland-Hodgman pass: keeps the part of `in` on the inside of `plane`.
int clip_against(const ClipPlanes& planes, int plane, const ClipVertex* in, int n,
                 ClipVertex* out) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % n];
    const float da = distance(planes, plane, a.clip);
    const float db = distance(planes, plane, b.clip);
    if (da >= 0.0f) out[m++] = a;  // a inside: keep it
    if ((da >= 0.0f) != (db >= 0.0f)) {
      // The edge crosses the plane: the cut point, attributes interpolated alike.
      const float t = da / (da - db);
      ClipVertex v;
      v.clip = a.clip + t * (b.clip - a.clip);
      v.bary = a.bary + t * (b.bary - a.bary);
      // Put the vertex exactly on near/far (w is the plane's depth there), so the piece
      // starts where a ray's valid range starts (t = near), and w stays > 0.
      if (plane == kNear) v.clip.w = planes.near;
      if (plane == kFar) v.clip.w = planes.far;
      out[m++] = v;
    }
  }
  assert(m <= kMaxClipVertices);
  return m;
}

}  // namespace

ClipResult clip_triangle(const ClipPlanes& planes, const glm::vec4 clip[3],
                         ClipVertex polygon[kMaxClipVertices], int& vertex_count) {
  const unsigned c0 = outcode(planes, clip[0]);
  const unsigned c1 = outcode(planes, clip[1]);
  const unsigned c2 = outcode(planes, clip[2]);
  polygon[0] = {clip[0], {0.0f, 0.0f}};
  polygon[1] = {clip[1], {1.0f, 0.0f}};
  polygon[2] = {clip[2], {0.0f, 1.0f}};
  vertex_count = 3;
  // Trivial reject: all three vertices outside the same plane (a half-space test, valid in
  // homogeneous space whatever the sign of w).
  if (c0 & c1 & c2) {
    vertex_count = 0;
    return ClipResult::Culled;
  }
  // Trivial accept: inside near, far and the guard band. (Outside the screen but inside the
  // band is fine: the bounding box clipped to the screen takes care of it.)
  const unsigned clip_mask = (c0 | c1 | c2) & kClipPlaneBits;
  if (clip_mask == 0) return ClipResult::Inside;

  // Sutherland-Hodgman, one plane at a time, only the planes some vertex is outside of.
  ClipVertex scratch[kMaxClipVertices];
  ClipVertex* in = polygon;
  ClipVertex* out = scratch;
  int n = 3;
  for (int p = 0; p < kPlaneCount && n >= 3; ++p) {
    if (!(clip_mask & (1u << p))) continue;
    n = clip_against(planes, p, in, n, out);
    std::swap(in, out);
  }
  if (in != polygon)
    for (int i = 0; i < n; ++i) polygon[i] = in[i];
  vertex_count = n >= 3 ? n : 0;
  return vertex_count ? ClipResult::Clipped : ClipResult::Culled;
}

}  // namespace rvr::raster

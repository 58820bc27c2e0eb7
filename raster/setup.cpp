// SPDX-License-Identifier: Apache-2.0
#include "raster/setup.h"

namespace rvr::raster {

FrontEnd make_front_end(const Camera& camera, bool cull_backfaces) {
  FrontEnd f;
  f.camera = &camera;
  f.clip_from_world = camera.clip_from_world();
  f.eye = camera.eye();
  f.width = camera.width();
  f.height = camera.height();
  f.cull_backfaces = cull_backfaces;
  f.planes.near = camera.params().near;
  f.planes.far = camera.params().far;
  // NDC spans the screen's `width` pixels with 2 units: the band adds kGuardBandPixels a side.
  f.planes.guard_x = 1.0f + 2.0f * kGuardBandPixels / float(f.width);
  f.planes.guard_y = 1.0f + 2.0f * kGuardBandPixels / float(f.height);
  return f;
}

namespace {

// Vertices through the perspective divide and the viewport, snapped to fixed point: 1 / w,
// the snapped position and what each coordinate's snap left (raster/unsnapped.h).
struct SnappedVertices {
  int32_t x[kMaxClipVertices], y[kMaxClipVertices];
  int8_t rx[kMaxClipVertices], ry[kMaxClipVertices];
  float inv_w[kMaxClipVertices];

  void snap_vertex(int k, const Camera& camera, const glm::vec4& clip) {
    inv_w[k] = 1.0f / clip.w;
    const glm::vec2 raster =
        camera.raster_from_ndc(glm::vec2(clip.x * inv_w[k], clip.y * inv_w[k]));
    x[k] = snap(raster.x);
    y[k] = snap(raster.y);
    rx[k] = snap_residual(raster.x, x[k]);
    ry[k] = snap_residual(raster.y, y[k]);
  }
};

}  // namespace

int process_triangle(const FrontEnd& f, const glm::vec3 world[3], uint32_t id, uint32_t local,
                     SetupTriangle out[kMaxClipTriangles],
                     ClipBarycentrics pieces[kMaxClipTriangles], FrontEndCounters& counters) {
  ++counters.in;
  // Step 1: culling, in world space, before any transform (the shared definition).
  if (f.cull_backfaces && is_back_facing(world, f.eye)) {
    ++counters.culled;
    return 0;
  }
  // Step 2: vertex stage, world -> clip.
  glm::vec4 clip[3];
  for (int k = 0; k < 3; ++k) clip[k] = f.clip_from_world * glm::vec4(world[k], 1.0f);
  // Step 3: clipping (near and far exactly, x and y only beyond the guard band). Most
  // triangles lie inside the band: they skip the clipper (same arithmetic as its result).
  const unsigned c0 = outcode(f.planes, clip[0]), c1 = outcode(f.planes, clip[1]),
                 c2 = outcode(f.planes, clip[2]);
  if (c0 & c1 & c2) {  // all outside one plane: nothing of it is visible
    ++counters.rejected;
    return 0;
  }
  if (((c0 | c1 | c2) & kClipPlaneBits) == 0) {
    ++counters.after_clipping;
    SnappedVertices v;
    for (int k = 0; k < 3; ++k) v.snap_vertex(k, *f.camera, clip[k]);
    if (setup_triangle(v.x, v.y, v.inv_w, nullptr, f.width, f.height, id, local, out[0], v.rx,
                       v.ry))
      return 1;
    ++counters.degenerate;
    return 0;
  }
  ClipVertex polygon[kMaxClipVertices];
  int n = 0;
  const ClipResult result = clip_triangle(f.planes, clip, polygon, n);
  if (result == ClipResult::Culled) {
    ++counters.clipped_away;
    return 0;
  }
  if (result == ClipResult::Clipped) ++counters.clipped;
  // Step 4: perspective divide, viewport, snap. Every vertex now has w >= near > 0.
  SnappedVertices v;
  float b1[kMaxClipVertices], b2[kMaxClipVertices];
  for (int k = 0; k < n; ++k) {
    v.snap_vertex(k, *f.camera, polygon[k].clip);
    b1[k] = polygon[k].bary.x;
    b2[k] = polygon[k].bary.y;
  }
  // Step 5: fan the polygon into triangles (0, k, k+1) and set each up.
  int produced = 0;
  for (int k = 1; k + 1 < n; ++k) {
    ++counters.after_clipping;
    const int32_t tx[3] = {v.x[0], v.x[k], v.x[k + 1]}, ty[3] = {v.y[0], v.y[k], v.y[k + 1]};
    const float tw[3] = {v.inv_w[0], v.inv_w[k], v.inv_w[k + 1]};
    const int8_t piece_rx[3] = {v.rx[0], v.rx[k], v.rx[k + 1]},
                 piece_ry[3] = {v.ry[0], v.ry[k], v.ry[k + 1]};
    ClipBarycentrics& piece = pieces[produced];
    piece = {{b1[0], b1[k], b1[k + 1]}, {b2[0], b2[k], b2[k + 1]}};
    if (!setup_triangle(tx, ty, tw, &piece, f.width, f.height, id, local, out[produced], piece_rx,
                        piece_ry)) {
      ++counters.degenerate;
      continue;
    }
    out[produced].source += uint32_t(produced);  // its entry in pieces
    ++produced;
  }
  return produced;
}

}  // namespace rvr::raster

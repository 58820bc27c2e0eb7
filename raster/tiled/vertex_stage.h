// SPDX-License-Identifier: Apache-2.0
#pragma once
// raster:tiled's vertex stage: an in-memory mesh's vertices are transformed, classified
// against the clip planes, divided, mapped to raster space and snapped once each, for all
// the triangles that share them (about six on a closed mesh), instead of once per triangle
// as raster/setup.h's process_triangle does. Eight vertices go at a time in SIMD lanes with
// the scalar path's float operations in the same order, so the bits are the same; and a
// triangle inside near, far and the guard band is then set up from its three projected
// vertices with process_triangle's result, bit for bit.
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>

#include "raster/setup.h"

namespace rvr::raster::tiled {

// A vertex run through the vertex stage.
struct ProjectedVertex {
  int32_t x, y;                   // snapped raster position, 1/256 pixel (valid when outcode
                                  //   has no clip bits)
  float inv_w;                    // 1 / view depth
  uint16_t outcode;               // raster/clip.h's outcode bits (12 of them)
  int8_t residual_x, residual_y;  // what snapping rounded off (fixed_point.h's snap_residual)
};
static_assert(sizeof(ProjectedVertex) == 16);

// One vertex, with the scalar operations of process_triangle.
ProjectedVertex project_vertex(const FrontEnd& front_end, glm::vec3 world);
// project_vertex for `count` vertices, 8 at a time in SIMD lanes: the same bits.
void project_vertices(const FrontEnd& front_end, const glm::vec3* world, size_t count,
                      ProjectedVertex* out);

// Whether a triangle of projected vertices can skip the general path: no culling asked, and
// inside near, far and the guard band (and not wholly outside one frustum plane either).
// Otherwise process_triangle must run, from the world positions.
inline bool projected_path_applies(const FrontEnd& f, const ProjectedVertex v[3]) {
  return !f.cull_backfaces && !(v[0].outcode & v[1].outcode & v[2].outcode) &&
         !((v[0].outcode | v[1].outcode | v[2].outcode) & kClipPlaneBits);
}

// process_triangle's result for such a triangle: one piece, or none when degenerate (false).
// Inline: the binning loop calls it per triangle.
inline bool process_projected_triangle(const FrontEnd& f, const ProjectedVertex v[3], uint32_t id,
                                       uint32_t local, SetupTriangle& out,
                                       FrontEndCounters& counters) {
  assert(projected_path_applies(f, v));
  ++counters.in;
  ++counters.after_clipping;
  const int32_t x[3] = {v[0].x, v[1].x, v[2].x}, y[3] = {v[0].y, v[1].y, v[2].y};
  const float inv_w[3] = {v[0].inv_w, v[1].inv_w, v[2].inv_w};
  const int8_t rx[3] = {v[0].residual_x, v[1].residual_x, v[2].residual_x};
  const int8_t ry[3] = {v[0].residual_y, v[1].residual_y, v[2].residual_y};
  if (setup_triangle(x, y, inv_w, nullptr, f.width, f.height, id, local, out, rx, ry)) return true;
  ++counters.degenerate;
  return false;
}

}  // namespace rvr::raster::tiled

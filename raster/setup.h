#pragma once
// The geometry front end shared by every raster variant: vertex stage (world -> clip with the
// shared camera's matrix), culling, clipping, perspective divide and viewport (the camera's
// raster_from_ndc), snapping to fixed point, and triangle setup (edge equations with the
// top-left fill rule, bounding box clipped to the screen). Variants differ only in how they
// visit the samples of a SetupTriangle; everything here is common to them, which is why
// their images are bit-identical.
#include <algorithm>
#include <cassert>
#include <cstdint>
#include <utility>

#include <glm/glm.hpp>

#include "common/camera.h"
#include "common/culling.h"
#include "raster/clip.h"
#include "raster/fixed_point.h"

namespace rvr::raster {

// A triangle ready for traversal: snapped, oriented, bounded. 96 bytes.
struct SetupTriangle {
  int32_t x[3], y[3];  // vertices in raster space, 1/256 pixel; ordered so that area > 0
  float inv_w[3];      // 1 / view depth per vertex, for perspective-correct interpolation
  float b1[3], b2[3];  // per vertex: barycentrics of vertex 1 and 2 of the ORIGINAL triangle
  int64_t area;        // twice the area in (1/256 px)^2, > 0; = e0 + e1 + e2 at any point
  int32_t x_lo, y_lo;  // pixel bounding box, clipped to the screen, inclusive; pixels whose
  int32_t x_hi, y_hi;  //   samples may be covered (empty when x_lo > x_hi or y_lo > y_hi)
  uint32_t id;         // global triangle id
  uint32_t local;      // index of the source triangle in its batch (for its attributes)
};
static_assert(sizeof(SetupTriangle) == 96, "bins hold one SetupTriangle per triangle");

// The three edge functions of a SetupTriangle. e_i is the weight of vertex i: the edge
// opposite it, from vertex i+1 to vertex i+2, evaluated at a sample p in fixed point:
//     e_i(p) = a_i * p.x + b_i * p.y + c_i,   e_0 + e_1 + e_2 = area.
// Top-left fill rule: a sample is covered when e_i > 0 for all i, or e_i == 0 on an edge that
// is a top or left edge. With y down and area > 0 (clockwise on screen), an edge is
//     top:  horizontal (dy == 0) and running to the right (dx > 0)   - interior below it;
//     left: running up the screen (dy < 0)                           - interior right of it.
// bias_i folds the rule into one comparison: covered  <=>  e_i + bias_i >= 0 for all i, with
// bias 0 on top-left edges and -1 elsewhere (e is an integer, so e > 0 <=> e - 1 >= 0).
struct EdgeEquations {
  int64_t a[3], b[3], c[3];
  int64_t bias[3];
};

// Written in place (a caller keeping e in a member reads it back lane by lane; building a
// temporary and copying it made the copy's wide loads wait on the narrow stores).
inline void make_edges(const SetupTriangle& t, EdgeEquations& e) {
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;  // the edge j -> k, opposite vertex i
    const int64_t dx = int64_t(t.x[k]) - t.x[j];
    const int64_t dy = int64_t(t.y[k]) - t.y[j];
    e.a[i] = -dy;
    e.b[i] = dx;
    e.c[i] = int64_t(t.x[j]) * t.y[k] - int64_t(t.y[j]) * t.x[k];
    const bool top_left = dy < 0 || (dy == 0 && dx > 0);  // the top-left fill rule
    e.bias[i] = top_left ? 0 : -1;
  }
}
inline EdgeEquations make_edges(const SetupTriangle& t) {
  EdgeEquations e;
  make_edges(t, e);
  return e;
}

inline int64_t evaluate(const EdgeEquations& e, int i, int64_t px, int64_t py) {
  return e.a[i] * px + e.b[i] * py + e.c[i];
}

// Counters of the front end, per thread.
struct FrontEndCounters {
  uint64_t in = 0;               // triangles entering
  uint64_t culled = 0;           // back-facing, outside the frustum, or clipped away
  uint64_t clipped = 0;          // went through the clipper
  uint64_t after_clipping = 0;   // triangles leaving the clipper (fans included)
  uint64_t degenerate = 0;       // of those, zero area after snapping: dropped
  void merge(const FrontEndCounters& o) {
    in += o.in; culled += o.culled; clipped += o.clipped;
    after_clipping += o.after_clipping; degenerate += o.degenerate;
  }
};

// What the front end needs from the camera and settings, built once per frame.
struct FrontEnd {
  const Camera* camera = nullptr;
  glm::mat4 clip_from_world{1.0f};
  glm::vec3 eye{0.0f};
  ClipPlanes planes{};
  int width = 0, height = 0;
  bool cull_backfaces = false;
};

FrontEnd make_front_end(const Camera& camera, bool cull_backfaces);

// Back-facing as every renderer defines it (common/culling.h), for a world-space triangle.
inline bool is_back_facing(const glm::vec3 p[3], glm::vec3 eye) { return rvr::is_back_facing(p[0], p[1], p[2], eye); }

// Runs one world-space triangle through the front end. Writes 0..kMaxClipTriangles setup
// triangles (non-degenerate, possibly with an empty bounding box) and returns how many.
int process_triangle(const FrontEnd& front_end, const glm::vec3 world[3], uint32_t id,
                     uint32_t local, SetupTriangle out[kMaxClipTriangles],
                     FrontEndCounters& counters);

// Snaps, orients and bounds one triangle given in raster space (pixels) with its per-vertex
// data; false when its area is zero. Exposed for tests that build raster-space cases.
// Inline, as are the projected path's two steps below: the binning loops call them per
// triangle, and inlined into those loops they take less of the frame (bunny 2 threads 8.2 ->
// 7.6 ms when they moved here from setup.cpp).
inline bool setup_triangle(const int32_t x_in[3], const int32_t y_in[3], const float inv_w[3],
                           const float b1[3], const float b2[3], int width, int height,
                           uint32_t id, uint32_t local, SetupTriangle& t) {
  // Step 1: twice the signed area, exactly, in int64 (see fixed_point.h for the bound).
  const int64_t area = (int64_t(x_in[1]) - x_in[0]) * (int64_t(y_in[2]) - y_in[0]) -
                       (int64_t(y_in[1]) - y_in[0]) * (int64_t(x_in[2]) - x_in[0]);
  if (area == 0) return false;  // zero area after snapping: no sample can be inside
  // Step 2: orient so that area > 0 (swap vertices 1 and 2 with all their data); both
  // windings are drawn, culling is decided before, in world space.
  int order[3] = {0, 1, 2};
  if (area < 0) std::swap(order[1], order[2]);
  for (int k = 0; k < 3; ++k) {
    t.x[k] = x_in[order[k]];
    t.y[k] = y_in[order[k]];
    t.inv_w[k] = inv_w[order[k]];
    t.b1[k] = b1[order[k]];
    t.b2[k] = b2[order[k]];
  }
  t.area = area < 0 ? -area : area;
  // Step 3: the pixels whose samples can be covered. Pixel x holds samples at
  // x * 256 + [0, 240] (offsets are multiples of 16 fixed units, at most 15/16 pixel).
  const int64_t min_x = std::min({t.x[0], t.x[1], t.x[2]});
  const int64_t max_x = std::max({t.x[0], t.x[1], t.x[2]});
  const int64_t min_y = std::min({t.y[0], t.y[1], t.y[2]});
  const int64_t max_y = std::max({t.y[0], t.y[1], t.y[2]});
  const int64_t last_offset = 15 * (kSubpixelScale / 16);
  // (arithmetic shifts: floor division by 256 for negative values too; ceil = -floor(-a))
  t.x_lo = int32_t(std::max<int64_t>(0, -((last_offset - min_x) >> kSubpixelBits)));
  t.y_lo = int32_t(std::max<int64_t>(0, -((last_offset - min_y) >> kSubpixelBits)));
  t.x_hi = int32_t(std::min<int64_t>(width - 1, max_x >> kSubpixelBits));
  t.y_hi = int32_t(std::min<int64_t>(height - 1, max_y >> kSubpixelBits));
  t.id = id;
  t.local = local;
  return true;
}

// A vertex run through the vertex stage once, for all the triangles that share it.
struct ProjectedVertex {
  int32_t x, y;      // snapped raster position, 1/256 pixel (valid when outcode has no clip bits)
  float inv_w;       // 1 / view depth
  uint32_t outcode;  // clip.h's outcode bits
};
ProjectedVertex project_vertex(const FrontEnd& front_end, glm::vec3 world);
// project_vertex for count vertices, 8 at a time in SIMD lanes: the same float operations in
// the same order, so the same bits.
void project_vertices(const FrontEnd& front_end, const glm::vec3* world, size_t count,
                      ProjectedVertex* out);

// Whether a triangle whose vertices were projected with project_vertex can skip the general
// path: no culling asked, and inside near, far and the guard band (not wholly outside one
// plane either). Then process_projected_triangle gives process_triangle's result, bit for bit,
// without the world positions (one piece, or none when degenerate: false); otherwise
// process_triangle must run.
inline bool projected_path_applies(const FrontEnd& f, const ProjectedVertex v[3]) {
  return !f.cull_backfaces && !(v[0].outcode & v[1].outcode & v[2].outcode) &&
         !((v[0].outcode | v[1].outcode | v[2].outcode) & kClipPlaneBits);
}

inline bool process_projected_triangle(const FrontEnd& f, const ProjectedVertex v[3],
                                       uint32_t id, uint32_t local, SetupTriangle& out,
                                       FrontEndCounters& counters) {
  assert(projected_path_applies(f, v));
  // Inside near, far and the guard band: the fast path of process_triangle, with the
  // vertices projected once for all the triangles that share them (same arithmetic).
  ++counters.in;
  ++counters.after_clipping;
  const int32_t x[3] = {v[0].x, v[1].x, v[2].x}, y[3] = {v[0].y, v[1].y, v[2].y};
  const float inv_w[3] = {v[0].inv_w, v[1].inv_w, v[2].inv_w};
  static constexpr float kB1[3] = {0.0f, 1.0f, 0.0f}, kB2[3] = {0.0f, 0.0f, 1.0f};
  if (setup_triangle(x, y, inv_w, kB1, kB2, f.width, f.height, id, local, out)) return true;
  ++counters.degenerate;
  return false;
}

}  // namespace rvr::raster

// SPDX-License-Identifier: Apache-2.0
#pragma once
// The geometry front end shared by every raster variant: vertex stage (world -> clip with the
// shared camera's matrix), culling, clipping, perspective divide and viewport (the camera's
// raster_from_ndc), snapping to fixed point, and triangle setup (edge equations with the
// top-left fill rule, bounding box clipped to the screen). Variants differ only in how they
// visit the samples of a SetupTriangle; everything here is common to them, which is why
// their images are bit-identical.
#include <algorithm>
#include <array>
#include <cassert>
#include <cstdint>
#include <glm/glm.hpp>
#include <utility>
#include <vector>

#include "common/frame/frame.h"  // kMaxImageSide
#include "common/render/counter_fields.h"
#include "common/render/culling.h"
#include "common/view/camera.h"
#include "raster/clip.h"
#include "raster/fixed_point.h"

namespace rvr::raster {

// Where a setup triangle's vertices sit in its source triangle (SetupTriangle::source), which
// is what its hits' barycentrics b1, b2 (of the source's vertices 1 and 2) come from:
inline constexpr uint32_t kSourceInOrder = 0;  // the source itself, vertices 0, 1, 2
inline constexpr uint32_t kSourceSwapped = 1;  // the source with vertices 1 and 2 exchanged
inline constexpr uint32_t kSourceClipped = 2;  // + i: a clipped piece, entry i of its table
// A clipped piece's entry: the source's b1, b2 at each of the piece's three vertices. Pieces
// are rare (near and far plane, beyond the guard band), so they live in a table beside the
// setups instead of in every setup.
struct ClipBarycentrics {
  float b1[3], b2[3];
};

// A triangle ready for traversal: snapped, oriented, bounded. Compact (raster:tiled's bins
// hold one per triangle, raster/tiled/bins.h), which is why the box is int16, the unsnapped
// position is a residual of 8 bits, and the barycentrics of a clipped piece live in a table
// beside it.
struct SetupTriangle {
  int32_t x[3], y[3];  // vertices in raster space, 1/256 pixel; ordered so that the area
                       //   (e0 + e1 + e2 at any point, make_edges) is > 0
  float inv_w[3];      // 1 / view depth per vertex, for perspective-correct interpolation
  uint32_t id;         // global triangle id
  int16_t x_lo, y_lo;  // pixel bounding box, clipped to the screen, inclusive; pixels whose
  int16_t x_hi, y_hi;  //   samples may be covered (empty when x_lo > x_hi or y_lo > y_hi;
                       //   then within [-1, width] x [-1, height], kMaxImageSide < 2^15)
  uint32_t local;      // index of the source triangle in its batch (for its attributes)
  uint32_t source;     // kSourceInOrder, kSourceSwapped, or kSourceClipped + table index
  int8_t residual_x[3], residual_y[3];  // the unsnapped vertices, fixed_point.h's snap_residual
};
static_assert(kMaxImageSide < 32767, "the box fits int16");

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

// The coverage test with the top-left rule: a sample is inside where each of its three edge
// values, after that edge's bias, is >= 0 (a negative weight puts it outside).
inline bool covered(const EdgeEquations& e, int64_t e0, int64_t e1, int64_t e2) {
  return e0 + e.bias[0] >= 0 && e1 + e.bias[1] >= 0 && e2 + e.bias[2] >= 0;
}

// Counters of the front end, per thread (common/render/stats.h defines each).
struct FrontEndCounters {
  uint64_t in = 0;              // triangles entering
  uint64_t culled = 0;          // back-facing (only when culling is asked)
  uint64_t rejected = 0;        // wholly outside one plane of the frustum: never clipped
  uint64_t clipped = 0;         // went through the clipper and were cut
  uint64_t clipped_away = 0;    // went through the clipper and nothing was left
  uint64_t after_clipping = 0;  // triangles leaving the clipper (fans included)
  uint64_t degenerate = 0;      // of those, zero area after snapping: dropped
  static constexpr auto fields() {
    using F = CounterField<FrontEndCounters>;
    return std::array{F{&FrontEndCounters::in, counter::kTrianglesIn},
                      F{&FrontEndCounters::culled, counter::kTrianglesCulled},
                      F{&FrontEndCounters::rejected, counter::kTrianglesRejected},
                      F{&FrontEndCounters::clipped, counter::kTrianglesClipped},
                      F{&FrontEndCounters::clipped_away, counter::kTrianglesClippedAway},
                      F{&FrontEndCounters::after_clipping, counter::kTrianglesAfterClipping},
                      F{&FrontEndCounters::degenerate, counter::kTrianglesDegenerate}};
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

// Back-facing as every renderer defines it (common/render/culling.h), for a world-space triangle.
inline bool is_back_facing(const glm::vec3 p[3], glm::vec3 eye) {
  return rvr::is_back_facing(p[0], p[1], p[2], eye);
}

// Runs one world-space triangle through the front end. Writes 0..kMaxClipTriangles setup
// triangles (non-degenerate, possibly with an empty bounding box) and returns how many; a
// clipped piece out[k] has source kSourceClipped + k, its barycentrics in pieces[k]
// (keep_setup moves both into a renderer's storage).
int process_triangle(const FrontEnd& front_end, const glm::vec3 world[3], uint32_t id,
                     uint32_t local, SetupTriangle out[kMaxClipTriangles],
                     ClipBarycentrics pieces[kMaxClipTriangles], FrontEndCounters& counters);

// Appends a process_triangle result to a renderer's setups and its clipped pieces' table,
// pointing a piece's source at its entry there.
inline void keep_setup(const SetupTriangle& t, const ClipBarycentrics pieces[kMaxClipTriangles],
                       SetupTriangle& slot, std::vector<ClipBarycentrics>& table) {
  slot = t;
  if (t.source < kSourceClipped) return;
  slot.source = kSourceClipped + uint32_t(table.size());
  table.push_back(pieces[t.source - kSourceClipped]);
}

// Twice the signed area of the snapped triangle (x, y), exactly, in int64 (see fixed_point.h
// for the bound): e_0 + e_1 + e_2 at any point, once oriented (make_edges).
inline int64_t twice_signed_area(const int32_t x[3], const int32_t y[3]) {
  return (int64_t(x[1]) - x[0]) * (int64_t(y[2]) - y[0]) -
         (int64_t(y[1]) - y[0]) * (int64_t(x[2]) - x[0]);
}

// Snaps, orients and bounds one triangle given in raster space (pixels) with its per-vertex
// data; false when its area is zero. `piece`: null for a source triangle itself (source then
// says whether vertices 1 and 2 were exchanged), or a clipped piece's barycentrics, reordered
// here with its vertices (source is then kSourceClipped; the caller adds the piece's index).
// residual_x, residual_y: what snapping rounded off each vertex (snap_residual), or null for
// vertices given exactly in fixed point.
// Inline: raster:tiled's binning loop calls it per triangle (raster/tiled/vertex_stage.h).
inline bool setup_triangle(const int32_t x_in[3], const int32_t y_in[3], const float inv_w[3],
                           ClipBarycentrics* piece, int width, int height, uint32_t id,
                           uint32_t local, SetupTriangle& t, const int8_t* residual_x = nullptr,
                           const int8_t* residual_y = nullptr) {
  // Step 1: twice the signed area, exactly
  const int64_t area = twice_signed_area(x_in, y_in);
  if (area == 0) return false;  // zero area after snapping: no sample can be inside
  // Step 2: orient so that area > 0 (swap vertices 1 and 2 with all their data); both
  // windings are drawn, culling is decided before, in world space.
  const bool swap = area < 0;
  const int v1 = swap ? 2 : 1, v2 = swap ? 1 : 2;
  t.x[0] = x_in[0], t.x[1] = x_in[v1], t.x[2] = x_in[v2];
  t.y[0] = y_in[0], t.y[1] = y_in[v1], t.y[2] = y_in[v2];
  t.inv_w[0] = inv_w[0], t.inv_w[1] = inv_w[v1], t.inv_w[2] = inv_w[v2];
  const int8_t none[3] = {0, 0, 0};
  const int8_t* rx = residual_x ? residual_x : none;
  const int8_t* ry = residual_y ? residual_y : none;
  t.residual_x[0] = rx[0], t.residual_x[1] = rx[v1], t.residual_x[2] = rx[v2];
  t.residual_y[0] = ry[0], t.residual_y[1] = ry[v1], t.residual_y[2] = ry[v2];
  if (piece) {
    if (swap) {
      std::swap(piece->b1[1], piece->b1[2]);
      std::swap(piece->b2[1], piece->b2[2]);
    }
    t.source = kSourceClipped;
  } else {
    t.source = swap ? kSourceSwapped : kSourceInOrder;
  }
  // Step 3: the pixels whose samples can be covered. Pixel x holds samples at
  // x * 256 + [0, 240] (offsets are multiples of 16 fixed units, at most 15/16 pixel).
  const int64_t min_x = std::min({t.x[0], t.x[1], t.x[2]});
  const int64_t max_x = std::max({t.x[0], t.x[1], t.x[2]});
  const int64_t min_y = std::min({t.y[0], t.y[1], t.y[2]});
  const int64_t max_y = std::max({t.y[0], t.y[1], t.y[2]});
  const int64_t last_offset = int64_t{15} * (kSubpixelScale / 16);
  // (arithmetic shifts: floor division by 256 for negative values too; ceil = -floor(-a));
  // an empty box stays empty within [-1, width] x [-1, height]
  t.x_lo = int16_t(std::clamp<int64_t>(-((last_offset - min_x) >> kSubpixelBits), 0, width));
  t.y_lo = int16_t(std::clamp<int64_t>(-((last_offset - min_y) >> kSubpixelBits), 0, height));
  t.x_hi = int16_t(std::clamp<int64_t>(max_x >> kSubpixelBits, -1, width - 1));
  t.y_hi = int16_t(std::clamp<int64_t>(max_y >> kSubpixelBits, -1, height - 1));
  t.id = id;
  t.local = local;
  return true;
}

}  // namespace rvr::raster

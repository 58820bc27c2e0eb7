#include "raster/setup.h"

#include <cmath>

#if defined(__AVX__)
#include <immintrin.h>
#endif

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

ProjectedVertex project_vertex(const FrontEnd& f, glm::vec3 world) {
  ProjectedVertex v;
  const glm::vec4 clip = f.clip_from_world * glm::vec4(world, 1.0f);
  v.outcode = outcode(f.planes, clip);
  // Only meaningful when the vertex needs no clipping (then w >= near > 0); otherwise the
  // triangle takes the clipper, which starts again from the world positions.
  v.inv_w = 1.0f / clip.w;
  const glm::vec2 raster = f.camera->raster_from_ndc(glm::vec2(clip.x * v.inv_w, clip.y * v.inv_w));
  v.x = snap(raster.x);
  v.y = snap(raster.y);
  return v;
}

void project_vertices(const FrontEnd& f, const glm::vec3* world, size_t count,
                      ProjectedVertex* out) {
  // 8 lanes of float and int32 (GCC/Clang vector extensions: AVX registers where the build
  // has them, split into narrower ones or scalars where it has not).
  typedef float F32x8 __attribute__((vector_size(32)));
  typedef int32_t I32x8 __attribute__((vector_size(32)));
  constexpr size_t kLanes = 8;
  const glm::mat4& m = f.clip_from_world;
  const ClipPlanes& planes = f.planes;
  const float width = float(f.camera->width()), height = float(f.camera->height());
  const float limit = kMaxCoordinatePixels;
  // snap, lane by lane: clamp, scale, round to nearest (lrint's rounding); a NaN gives 0,
  // as the scalar path's 64-bit lrint truncated to 32 bits does
  // (by reference: a 32-byte vector passed or returned by value changes the ABI without AVX)
  auto snap_lanes = [limit](const F32x8& raster, I32x8& fixed) {
    const F32x8 clamped = raster < -limit  ? F32x8{} - limit
                          : raster > limit ? F32x8{} + limit
                                           : raster;
    const F32x8 scaled = clamped * float(kSubpixelScale);
#if defined(__AVX__)
    // rounds by MXCSR, to nearest as lrint does; NaN lanes come out as INT32_MIN: zero them
    const I32x8 rounded = I32x8(_mm256_cvtps_epi32(__m256(scaled)));
    fixed = scaled == scaled ? rounded : I32x8{};
#else
    for (size_t l = 0; l < kLanes; ++l) fixed[l] = int32_t(std::lrint(scaled[l]));
#endif
  };
  size_t v = 0;
  for (; v + kLanes <= count; v += kLanes) {
    F32x8 x, y, z;
    for (size_t l = 0; l < kLanes; ++l) {
      x[l] = world[v + l].x;
      y[l] = world[v + l].y;
      z[l] = world[v + l].z;
    }
    // glm's mat4 * vec4(world, 1): (m0 x + m1 y) + (m2 z + m3 * 1), column by column
    F32x8 clip[4];
    for (int r = 0; r < 4; ++r) clip[r] = (m[0][r] * x + m[1][r] * y) + (m[2][r] * z + m[3][r]);
    const F32x8 &cx = clip[0], &cy = clip[1], &cw = clip[3];
    // clip.h's outcode, lane by lane
    const F32x8 gx = planes.guard_x * cw, gy = planes.guard_y * cw;
    const I32x8 code = ((cw - planes.near < 0.0f) & 1) | ((planes.far - cw < 0.0f) & 2) |
                       ((gx + cx < 0.0f) & 4) | ((gx - cx < 0.0f) & 8) |
                       ((gy + cy < 0.0f) & 16) | ((gy - cy < 0.0f) & 32) |
                       ((cw + cx < 0.0f) & 256) | ((cw - cx < 0.0f) & 512) |
                       ((cw + cy < 0.0f) & 1024) | ((cw - cy < 0.0f) & 2048);
    const F32x8 inv_w = 1.0f / cw;
    // Camera::raster_from_ndc
    const F32x8 rx = (cx * inv_w + 1.0f) * 0.5f * width;
    const F32x8 ry = (1.0f - cy * inv_w) * 0.5f * height;
    I32x8 sx, sy;
    snap_lanes(rx, sx);
    snap_lanes(ry, sy);
    for (size_t l = 0; l < kLanes; ++l)
      out[v + l] = ProjectedVertex{sx[l], sy[l], inv_w[l], uint32_t(code[l])};
  }
  for (; v < count; ++v) out[v] = project_vertex(f, world[v]);
}

int process_triangle(const FrontEnd& f, const glm::vec3 world[3], uint32_t id, uint32_t local,
                     SetupTriangle out[kMaxClipTriangles], ClipBarycentrics pieces[kMaxClipTriangles],
                     FrontEndCounters& counters) {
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
    ++counters.culled;
    return 0;
  }
  if (((c0 | c1 | c2) & kClipPlaneBits) == 0) {
    ++counters.after_clipping;
    int32_t x[3], y[3];
    float inv_w[3];
    for (int k = 0; k < 3; ++k) {
      inv_w[k] = 1.0f / clip[k].w;
      const glm::vec2 raster =
          f.camera->raster_from_ndc(glm::vec2(clip[k].x * inv_w[k], clip[k].y * inv_w[k]));
      x[k] = snap(raster.x);
      y[k] = snap(raster.y);
    }
    if (setup_triangle(x, y, inv_w, nullptr, f.width, f.height, id, local, out[0])) return 1;
    ++counters.degenerate;
    return 0;
  }
  ClipVertex polygon[kMaxClipVertices];
  int n = 0;
  const ClipResult result = clip_triangle(f.planes, clip, polygon, n);
  if (result == ClipResult::Culled) {
    ++counters.culled;
    return 0;
  }
  if (result == ClipResult::Clipped) ++counters.clipped;
  // Step 4: perspective divide, viewport, snap. Every vertex now has w >= near > 0.
  int32_t x[kMaxClipVertices], y[kMaxClipVertices];
  float inv_w[kMaxClipVertices], b1[kMaxClipVertices], b2[kMaxClipVertices];
  for (int k = 0; k < n; ++k) {
    const glm::vec4& c = polygon[k].clip;
    inv_w[k] = 1.0f / c.w;
    const glm::vec2 raster = f.camera->raster_from_ndc(glm::vec2(c.x * inv_w[k], c.y * inv_w[k]));
    x[k] = snap(raster.x);
    y[k] = snap(raster.y);
    b1[k] = polygon[k].bary.x;
    b2[k] = polygon[k].bary.y;
  }
  // Step 5: fan the polygon into triangles (0, k, k+1) and set each up.
  int produced = 0;
  for (int k = 1; k + 1 < n; ++k) {
    ++counters.after_clipping;
    const int32_t tx[3] = {x[0], x[k], x[k + 1]}, ty[3] = {y[0], y[k], y[k + 1]};
    const float tw[3] = {inv_w[0], inv_w[k], inv_w[k + 1]};
    ClipBarycentrics& piece = pieces[produced];
    piece = {{b1[0], b1[k], b1[k + 1]}, {b2[0], b2[k], b2[k + 1]}};
    if (!setup_triangle(tx, ty, tw, &piece, f.width, f.height, id, local, out[produced])) {
      ++counters.degenerate;
      continue;
    }
    out[produced].source += uint32_t(produced);  // its entry in pieces
    ++produced;
  }
  return produced;
}

}  // namespace rvr::raster

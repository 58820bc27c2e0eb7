// SPDX-License-Identifier: Apache-2.0
#pragma once
// The scene drawn as an application draws it for speed, for the performance report's peer
// ("llvmpipe at its best"): vertex arrays and glDrawElements, so each vertex is transformed
// once; GL's own interpolation of position, normal and uv; Phong; an RGBA8 colour buffer and a
// 24-bit depth buffer, nothing else. The witness (gl_frame.h) draws the same image but keeps
// what a test instrument needs (float colour, ids, view depth, per-sample hits), which costs
// llvmpipe about twice the time; bench_llvmpipe times both.
//
// Not a registered renderer: it keeps no triangle ids or view depth, so `rvr compare` and
// `--id-out` could not use it. tests/gl checks its colour against the witness's.
#include <cstdint>

#include "common/frame/frame.h"
#include "common/render/renderer.h"
#include "common/render/stats.h"
#include "common/util/memory_booking.h"
#include "gl/context.h"
#include "gl/gl_api.h"
#include "gl/gl_objects.h"
#include "gl/texture_buffers.h"

namespace rvr::gl {

class AppFrame {
 public:
  // Uploads, compiles, allocates and draws once (the warm-up); throws InputError for what it
  // does not draw: anything but Phong at 1 sample per pixel, and what the witness refuses.
  // Its GL objects and ledger entries are released with it.
  AppFrame(const ContextLock& lock, const Scene& scene, const RenderSettings& settings,
           Stats& stats);

  void draw();  // clear + glDrawElements + glFinish
  // The last draw's colour into `frame` (8-bit values as linear floats); its triangle ids
  // and depths are left kNoTriangle and +inf: this frame does not know them.
  void read_colour(Frame& frame);
  size_t triangles_drawn() const { return triangles_; }

 private:
  Stats& stats_;
  TextureBuffers materials_;
  int width_, height_;
  glm::vec3 background_;
  size_t triangles_ = 0;
  GLuint program_ = 0;  // kept in cached_program's cache
  GlVertexArray vertex_array_;
  GlFramebuffer framebuffer_;
  GlBuffer positions_, normals_, uvs_, indices_;
  GlRenderbuffer colour_buffer_, depth_buffer_;
  MemoryBooking scene_bytes_, framebuffer_bytes_;
};

}  // namespace rvr::gl

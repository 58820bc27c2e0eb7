// SPDX-License-Identifier: Apache-2.0
#pragma once
// One render's GL side: the scene in texture buffers, the draw program, the framebuffers.
// Made from a scene and settings (the build phase: upload, compile, allocate, and one warm-up
// draw, since llvmpipe compiles its shader variants at the first draw), then drawn (clear +
// draw + glFinish: the render phase) as often as wanted, and read back into a Frame: resolve
// pass and glReadPixels, in no phase (the other renderers write their samples in place).
//
// gl:llvmpipe (gl_renderer.cpp) is make, draw, read; bench_llvmpipe makes one and times draw.
#include <cstdint>
#include <vector>

#include "common/frame/frame.h"
#include "common/render/renderer.h"
#include "common/render/stats.h"
#include "common/shading/shading.h"
#include "common/util/memory_booking.h"
#include "gl/context.h"
#include "gl/gl_api.h"
#include "gl/gl_objects.h"
#include "gl/texture_buffers.h"

namespace rvr::gl {

// Bytes per sample of the draw framebuffer's attachments (RGBA32F, R32UI, R32F, 32-bit depth)
// and of the resolve pass's targets at spp > 1 (the same less the depth buffer): what GlFrame
// books, and what gl:llvmpipe's memory estimate counts.
inline constexpr int64_t kDrawBytesPerSample = 16 + 4 + 4 + 4;
inline constexpr int64_t kResolveBytesPerSample = 16 + 4 + 4;

// Throws InputError for settings gl:llvmpipe cannot honour (shadows, per-sample cost,
// wireframes, a sample count whose positions GL does not share, sizes beyond GL's limits);
// the first words of each message name the renderer and the setting. Needs `lock` held.
void check_gl_settings(const ContextLock& lock, const RenderSettings& settings);

class GlFrame {
 public:
  // Checks the settings, then builds; the GL bytes go to stats.memory (scene buffers and
  // textures under SceneGeometry, attachments under Framebuffers, the resolve pass's targets
  // under Scratch) and are released with the frame.
  GlFrame(const ContextLock& lock, const Scene& scene, const RenderSettings& settings,
          Stats& stats);
  GlFrame(const GlFrame&) = delete;
  GlFrame& operator=(const GlFrame&) = delete;

  // Clear (background, kNoTriangle, +inf) + draw + glFinish; counts samples passing the depth
  // test (GL_SAMPLES_PASSED) into samples_passed().
  void draw();
  // The last draw into `frame` (resized; its bytes booked): colour, depth and triangle per
  // sample, Frame's layout (row 0 at the top, sample s of pixel (x, y) at (y*w + x)*spp + s).
  void read(Frame& frame);

  uint64_t samples_passed() const { return samples_passed_; }
  size_t triangles_drawn() const { return triangles_drawn_; }

 private:
  void upload(const Scene& scene, const Camera& camera, const std::vector<uint32_t>* kept);
  void make_targets();
  void set_uniforms();  // the program is shared (cached_program): set before every draw
  void bind_draw_state();

  Stats& stats_;
  TextureBuffers buffers_;
  int width_, height_, spp_;
  glm::vec3 background_;
  glm::vec3 ray_forward_, ray_right_, ray_up_;
  float depth_scale_;  // 2^-k with far * 2^-k <= 1/2: view depth into the depth buffer, exactly
  // A power of two g: the viewport is g times the image's size, centred on it, and clip x and
  // y are divided by g, so every vertex maps to the same window position, bit for bit, while
  // GL clips only what reaches g times beyond the image (a guard band, as raster:tiled has).
  float guard_band_ = 1.0f;
  ShadingContext shading_;
  size_t triangles_drawn_ = 0;
  uint64_t samples_passed_ = 0;
  GLuint draw_program_ = 0, resolve_program_ = 0;  // kept in cached_program's cache
  GlVertexArray vertex_array_;
  GlQuery query_;
  GlFramebuffer draw_framebuffer_, resolve_framebuffer_;
  std::vector<GlTexture> textures_;  // attachments of both framebuffers
  GlRenderbuffer depth_buffer_;
  MemoryBooking framebuffer_bytes_, scratch_bytes_;
};

}  // namespace rvr::gl

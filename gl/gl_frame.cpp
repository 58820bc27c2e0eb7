// SPDX-License-Identifier: Apache-2.0
#include "gl/gl_frame.h"

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "common/render/culling.h"
#include "common/shading/shading.h"
#include "common/util/error.h"
#include "gl/programs.h"
#include "gl/sample_positions.h"

namespace rvr::gl {

void check_gl_settings(const ContextLock& lock, const RenderSettings& settings) {
  check_render_settings(settings);  // size, spp, threads
  if (settings.shadows)
    throw_input_error(
        "gl:llvmpipe: no shadows: they need a shadow ray per sample and light, and OpenGL "
        "draws without rays (use raycast:embree, or render without --shadows)");
  if (settings.collect_cost)
    throw_input_error(
        "gl:llvmpipe: no per-sample cost: llvmpipe does not say how much work each sample "
        "took (render without the cost view)");
  if (settings.wireframe != LineAlgorithm::None)
    throw_input_error(
        "gl:llvmpipe: no wireframe: the edges are drawn by raster:*'s line algorithms (use "
        "a raster:* renderer)");
  if (settings.deferred)
    throw_input_error(
        "gl:llvmpipe: no deferred shading: OpenGL shades each fragment as it draws it; the "
        "image is the same without --deferred");
  const std::string mismatch = sample_pattern_mismatch(settings.spp);
  if (!mismatch.empty())
    throw_input_error("gl:llvmpipe: cannot draw " + std::to_string(settings.spp) +
                      " samples per pixel with rvr's sample positions: " + mismatch);
  const ContextInfo& info = lock.info();
  if (int64_t(settings.width) * settings.spp > info.max_texture_size ||
      settings.height > info.max_texture_size)
    throw_input_error("gl:llvmpipe: " + std::to_string(settings.width) + "x" +
                      std::to_string(settings.height) + " at " + std::to_string(settings.spp) +
                      " spp needs a target wider than GL_MAX_TEXTURE_SIZE = " +
                      std::to_string(info.max_texture_size) + " (width * spp)");
}

GlFrame::GlFrame(const ContextLock& lock, const Scene& scene, const RenderSettings& settings,
                 Stats& stats)
    : stats_(stats),
      buffers_(stats),
      width_(settings.width),
      height_(settings.height),
      spp_(settings.spp),
      background_(scene.background) {
  check_gl_settings(lock, settings);
  const Camera camera = make_camera(scene, settings);
  // far = m 2^e with 1/2 <= m < 1: every view depth (at most far, and a little more where it
  // is interpolated) times 2^-(e+1) is at most 1/2, inside the depth buffer's [0, 1]
  int far_exponent = 0;
  std::frexp(camera.params().far, &far_exponent);
  depth_scale_ = std::ldexp(1.0f, -(far_exponent + 1));
  // llvmpipe clips every triangle at the viewport's sides, where raster:tiled draws it whole
  // (its fixed-point range is its guard band); a cut triangle's new vertices round their own
  // way, and samples along its cut edges can change sides. A viewport kGuardBand times the
  // image, with clip x and y divided by as much, keeps GL's window positions bit for bit (a
  // power of two scales exactly: ndc / g * (g W / 2) + W / 2 is the same sum) and moves
  // its clipping out of the image.
  GLint max_viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
  constexpr float kGuardBand = 4.0f;
  for (guard_band_ = kGuardBand; guard_band_ > 1.0f; guard_band_ *= 0.5f)
    if (guard_band_ * float(width_) <= float(max_viewport[0]) &&
        guard_band_ * float(height_) <= float(max_viewport[1]))
      break;
  // Camera::column_term and row_term at ndc 1: the ray through ndc (sx, sy) is
  // forward + sx * right + sy * up with these (the sample rays of spp > 1).
  {
    const CameraParams& c = camera.params();
    const double tan_half =
        std::tan(0.5 * double(c.fov_y_degrees) * 3.14159265358979323846 / 180.0);
    ray_forward_ = camera.forward();
    ray_right_ =
        glm::vec3(glm::dvec3(camera.right()) * (tan_half * double(c.width) / double(c.height)));
    ray_up_ = glm::vec3(glm::dvec3(camera.up()) * tan_half);
  }
  shading_ = make_shading_context(scene, camera, settings.shading);
  const ShadingContext& shading = shading_;
  if (shading.lights.size() > kMaxLights)
    throw_input_error("gl:llvmpipe: " + std::to_string(shading.lights.size()) +
                      " lights; the draw program takes at most " + std::to_string(kMaxLights));
  const TriangleMesh& mesh = scene.mesh;
  const uint64_t tbo_limit = uint64_t(lock.info().max_texture_buffer_size);
  if (largest_texture_buffer(scene) > tbo_limit)
    throw_input_error("gl:llvmpipe: " + std::to_string(mesh.triangle_count()) + " triangles, " +
                      std::to_string(mesh.vertex_count()) + " vertices and their texels need " +
                      std::to_string(largest_texture_buffer(scene)) +
                      " texels in one GL texture buffer, more than it holds (" +
                      std::to_string(tbo_limit) + ")");

  std::vector<uint32_t> kept;
  if (settings.cull_backfaces) kept = kept_triangles(mesh, camera.eye(), true);
  triangles_drawn_ = settings.cull_backfaces ? kept.size() : mesh.triangle_count();
  upload(scene, camera, settings.cull_backfaces ? &kept : nullptr);
  draw_program_ =
      cached_program(draw_program_sources(settings.shading, shading.lights.size(),
                                          settings.cull_backfaces, !mesh.uvs.empty(), spp_ > 1));
  if (spp_ > 1) resolve_program_ = cached_program(resolve_program_sources());
  vertex_array_ = GlVertexArray::make();  // empty: the vertex shader fetches what it needs
  query_ = GlQuery::make();
  make_targets();
  check_gl("setting up the scene and framebuffers");
  // Warm-up: llvmpipe compiles its shader variants at the first draw that needs them.
  glBindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer_.get());
  bind_draw_state();
  glDrawArrays(GL_TRIANGLES, 0, triangles_drawn_ ? 3 : 0);
  glFinish();
  check_gl("compiling the shaders");
}

void GlFrame::upload(const Scene& scene, const Camera& camera, const std::vector<uint32_t>* kept) {
  const TriangleMesh& mesh = scene.mesh;
  buffers_.add(unit::kIndices, GL_R32UI, mesh.indices);
  buffers_.add(unit::kPositions, GL_RGB32F, mesh.positions);
  // Each vertex's clip position in raster:tiled's float arithmetic (raster/setup.cpp), not
  // the shader's: llvmpipe rounds its own matrix product otherwise (its multiplies and adds
  // in another order, some fused), and a vertex next to a half fixed unit then snaps to the
  // neighbouring position. GL still clips, divides, maps to the viewport and snaps it.
  std::vector<glm::vec4> clip(mesh.positions.size());
  const glm::mat4& clip_from_world = camera.clip_from_world();
  const float to_guard_band = 1.0f / guard_band_;  // a power of two: exact
  for (size_t v = 0; v < clip.size(); ++v) {
    clip[v] = clip_from_world * glm::vec4(mesh.positions[v], 1.0f);
    clip[v].x *= to_guard_band;
    clip[v].y *= to_guard_band;
  }
  buffers_.add(unit::kClipPositions, GL_RGBA32F, clip);
  buffers_.add(unit::kNormals, GL_RGB32F, mesh.normals);
  buffers_.add(unit::kUvs, GL_RG32F, mesh.uvs);
  buffers_.add_materials(scene);
  if (kept)
    buffers_.add(unit::kKept, GL_R32UI, *kept);
  else
    buffers_.add(unit::kKept, GL_R32UI, nullptr, 0);
  check_gl("uploading the scene");
}

void GlFrame::make_targets() {
  const int64_t samples = int64_t(width_) * height_ * spp_;
  const GLenum formats[3] = {GL_RGBA32F, GL_R32UI, GL_R32F};  // kColorAttachment, ...
  const GLenum draw_buffers[3] = {GL_COLOR_ATTACHMENT0 + kColorAttachment,
                                  GL_COLOR_ATTACHMENT0 + kTriangleAttachment,
                                  GL_COLOR_ATTACHMENT0 + kDepthAttachment};
  auto attach = [&](GLenum target, int w, int h, int samples_per_pixel) {
    for (int a = 0; a < 3; ++a) {
      textures_.push_back(GlTexture::make());
      const GLuint texture = textures_.back().get();
      glBindTexture(target, texture);
      if (target == GL_TEXTURE_2D_MULTISAMPLE) {
        // Fixed locations: every pixel uses the pattern sample_pattern_mismatch checked.
        glTexImage2DMultisample(target, samples_per_pixel, formats[a], w, h, GL_TRUE);
      } else {
        glTexStorage2D(target, 1, formats[a], w, h);
      }
      glFramebufferTexture2D(GL_FRAMEBUFFER, draw_buffers[a], target, texture, 0);
    }
    glDrawBuffers(3, draw_buffers);
  };

  // The framebuffer the scene is drawn into: spp samples per pixel.
  draw_framebuffer_ = GlFramebuffer::make();
  glBindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer_.get());
  attach(spp_ > 1 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D, width_, height_, spp_);
  depth_buffer_ = GlRenderbuffer::make();
  glBindRenderbuffer(GL_RENDERBUFFER, depth_buffer_.get());
  if (spp_ > 1)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, spp_, GL_DEPTH_COMPONENT32F, width_, height_);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width_, height_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                            depth_buffer_.get());
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw_input_error("gl:llvmpipe: llvmpipe cannot make the " + std::to_string(spp_) +
                      "-sample framebuffer");
  framebuffer_bytes_ =
      MemoryBooking(stats_.memory, MemoryCategory::Framebuffers, samples * kDrawBytesPerSample);

  // The resolve pass's targets: one texel per sample, (x * spp + s, y).
  if (spp_ > 1) {
    resolve_framebuffer_ = GlFramebuffer::make();
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_framebuffer_.get());
    attach(GL_TEXTURE_2D, width_ * spp_, height_, 1);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw_input_error("gl:llvmpipe: llvmpipe cannot make the resolve pass's framebuffer");
    scratch_bytes_ =
        MemoryBooking(stats_.memory, MemoryCategory::Scratch, samples * kResolveBytesPerSample);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void GlFrame::set_uniforms() {
  const GLuint p = draw_program_;
  auto at = [p](const char* name) { return glGetUniformLocation(p, name); };
  // glm is column-major, as GL.
  glProgramUniform2f(p, at("viewport_size"), float(width_), float(height_));
  glProgramUniform3fv(p, at("ray_forward"), 1, &ray_forward_[0]);
  glProgramUniform3fv(p, at("ray_right"), 1, &ray_right_[0]);
  glProgramUniform3fv(p, at("ray_up"), 1, &ray_up_[0]);
  glProgramUniform1f(p, at("depth_scale"), depth_scale_);
  set_shading_uniforms(p, shading_);
}

void GlFrame::bind_draw_state() {
  buffers_.bind();
  // g times the image, centred on it: scale g W / 2, translate W / 2 (floats: for an odd
  // width the corner is not a whole pixel)
  const float w = float(width_), h = float(height_), g = guard_band_;
  glViewportIndexedf(0, -0.5f * (g - 1.0f) * w, -0.5f * (g - 1.0f) * h, g * w, g * h);
  glUseProgram(draw_program_);
  set_uniforms();
  glBindVertexArray(vertex_array_.get());
  glEnable(GL_DEPTH_TEST);
  // the nearest view depth wins (the fragment shader writes it); the first drawn of equal
  // depths, as in raster
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);  // culling, when asked, is decided in world space (kept list)
  glDisable(GL_BLEND);
  glDisable(GL_DITHER);
  glDisable(GL_FRAMEBUFFER_SRGB);
  if (spp_ > 1) {
    // Every sample its own fragment: Frame keeps colour, depth and id per sample.
    glEnable(GL_MULTISAMPLE);
    glEnable(GL_SAMPLE_SHADING);
    glMinSampleShading(1.0f);
  } else {
    glDisable(GL_SAMPLE_SHADING);
  }
}

void GlFrame::draw() {
  glBindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer_.get());
  bind_draw_state();
  const float color[4] = {background_.x, background_.y, background_.z, 1.0f};
  const GLuint none[4] = {kNoTriangle, kNoTriangle, kNoTriangle, kNoTriangle};
  const float inf = std::numeric_limits<float>::infinity();
  const float far[4] = {inf, inf, inf, inf};
  const float depth_one = 1.0f;
  glClearBufferfv(GL_COLOR, kColorAttachment, color);
  glClearBufferuiv(GL_COLOR, kTriangleAttachment, none);
  glClearBufferfv(GL_COLOR, kDepthAttachment, far);
  glClearBufferfv(GL_DEPTH, 0, &depth_one);
  glBeginQuery(GL_SAMPLES_PASSED, query_.get());
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(3 * triangles_drawn_));
  glEndQuery(GL_SAMPLES_PASSED);
  glFinish();
  GLuint passed = 0;  // libOSMesa exports no glGetQueryObjectui64v; 2^32 samples is plenty
  glGetQueryObjectuiv(query_.get(), GL_QUERY_RESULT, &passed);
  samples_passed_ = passed;
  check_gl("drawing");
}

void GlFrame::read(Frame& frame) {
  frame.resize_for_overwrite(width_, height_, spp_, false, &stats_.memory);
  GLuint source = draw_framebuffer_.get();
  if (spp_ > 1) {
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_framebuffer_.get());
    glViewport(0, 0, width_ * spp_, height_);
    glUseProgram(resolve_program_);
    glProgramUniform1i(resolve_program_, glGetUniformLocation(resolve_program_, "spp"), spp_);
    for (int a = 0; a < 3; ++a) {
      glActiveTexture(GLenum(GL_TEXTURE0 + a));
      glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, textures_[size_t(a)].get());
    }
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SAMPLE_SHADING);
    glBindVertexArray(vertex_array_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    source = resolve_framebuffer_.get();
  }
  // GL's window row 0 is our top row (programs.h), so rows come back in Frame's order.
  const int w = width_ * spp_;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0 + kColorAttachment);
  glReadPixels(0, 0, w, height_, GL_RGB, GL_FLOAT, frame.color.data());
  glReadBuffer(GL_COLOR_ATTACHMENT0 + kTriangleAttachment);
  glReadPixels(0, 0, w, height_, GL_RED_INTEGER, GL_UNSIGNED_INT, frame.triangle.data());
  glReadBuffer(GL_COLOR_ATTACHMENT0 + kDepthAttachment);
  glReadPixels(0, 0, w, height_, GL_RED, GL_FLOAT, frame.depth.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("reading the frame back");
}

}  // namespace rvr::gl

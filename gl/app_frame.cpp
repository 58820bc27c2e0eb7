// SPDX-License-Identifier: Apache-2.0
#include "gl/app_frame.h"

#include <limits>
#include <string>
#include <vector>

#include "common/shading/shading.h"
#include "common/util/error.h"
#include "common/view/camera.h"
#include "gl/gl_frame.h"
#include "gl/programs.h"

namespace rvr::gl {

namespace {
constexpr int64_t kBytesPerSample = 4 + 4;  // RGBA8, 24-bit depth (+ 8 unused bits)
}

AppFrame::AppFrame(const ContextLock& lock, const Scene& scene, const RenderSettings& settings,
                   Stats& stats)
    : stats_(stats),
      materials_(stats),
      width_(settings.width),
      height_(settings.height),
      background_(scene.background) {
  check_gl_settings(lock, settings);
  if (settings.spp != 1 || settings.shading != ShadingMode::Phong)
    throw_input_error(
        "gl:llvmpipe's application draw: Phong at 1 sample per pixel only (it is the "
        "performance peer; the witness, gl:llvmpipe, draws the rest)");
  const Camera camera = make_camera(scene, settings);
  const ShadingContext shading = make_shading_context(scene, camera, settings.shading);
  if (shading.lights.size() > kMaxLights)
    throw_input_error("gl:llvmpipe: " + std::to_string(shading.lights.size()) +
                      " lights; the draw program takes at most " + std::to_string(kMaxLights));
  if (largest_texture_buffer(scene) > uint64_t(lock.info().max_texture_buffer_size))
    throw_input_error(
        "gl:llvmpipe: the scene needs more texels in one texture buffer than "
        "GL_MAX_TEXTURE_BUFFER_SIZE = " +
        std::to_string(lock.info().max_texture_buffer_size));
  const TriangleMesh& mesh = scene.mesh;
  triangles_ = mesh.triangle_count();
  materials_.add_materials(scene);
  vertex_array_ = GlVertexArray::make();
  glBindVertexArray(vertex_array_.get());
  int64_t scene_bytes = 0;
  auto array = [&](int location, int components, GlBuffer& buffer, const void* data, size_t bytes) {
    buffer = GlBuffer::make();
    glBindBuffer(GL_ARRAY_BUFFER, buffer.get());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
    glVertexAttribPointer(GLuint(location), components, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(GLuint(location));
    scene_bytes += int64_t(bytes);
  };
  array(0, 3, positions_, mesh.positions.data(), mesh.positions.size() * 12);
  array(1, 3, normals_, mesh.normals.data(), mesh.normals.size() * 12);
  if (!mesh.uvs.empty()) {
    array(2, 2, uvs_, mesh.uvs.data(), mesh.uvs.size() * 8);
  } else {
    glDisableVertexAttribArray(2);
    glVertexAttrib2f(2, 0.0f, 0.0f);  // a Triangle's uvs when the mesh has none
  }
  indices_ = GlBuffer::make();
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * 12), mesh.indices.data(),
               GL_STATIC_DRAW);
  scene_bytes += int64_t(mesh.indices.size() * 12);
  scene_bytes_ = MemoryBooking(stats_.memory, MemoryCategory::SceneGeometry, scene_bytes);

  program_ = cached_program(application_program_sources(shading.lights.size(), !mesh.uvs.empty()));
  const glm::mat4 clip_from_world = camera.clip_from_world();
  glProgramUniformMatrix4fv(program_, glGetUniformLocation(program_, "clip_from_world"), 1,
                            GL_FALSE, &clip_from_world[0][0]);
  set_shading_uniforms(program_, shading);

  colour_buffer_ = GlRenderbuffer::make();
  glBindRenderbuffer(GL_RENDERBUFFER, colour_buffer_.get());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
  depth_buffer_ = GlRenderbuffer::make();
  glBindRenderbuffer(GL_RENDERBUFFER, depth_buffer_.get());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width_, height_);
  framebuffer_ = GlFramebuffer::make();
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                            colour_buffer_.get());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                            depth_buffer_.get());
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw_input_error("gl:llvmpipe: llvmpipe cannot make an RGBA8 + 24-bit depth framebuffer");
  framebuffer_bytes_ = MemoryBooking(stats_.memory, MemoryCategory::Framebuffers,
                                     int64_t(width_) * height_ * kBytesPerSample);
  check_gl("setting up the application draw");
  draw();  // warm-up: llvmpipe compiles its shader variants at the first draw
}

void AppFrame::draw() {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  materials_.bind();
  glViewport(0, 0, width_, height_);
  glUseProgram(program_);
  glBindVertexArray(vertex_array_.get());
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CW);  // the y flip turns the eye's counter-clockwise into GL's clockwise
  glDisable(GL_BLEND);
  glDisable(GL_DITHER);
  glDisable(GL_MULTISAMPLE);
  glClearColor(background_.x, background_.y, background_.z, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDrawElements(GL_TRIANGLES, GLsizei(3 * triangles_), GL_UNSIGNED_INT, nullptr);
  glFinish();
  check_gl("drawing");
}

void AppFrame::read_colour(Frame& frame) {
  frame.resize_for_overwrite(width_, height_, 1, false, &stats_.memory);
  std::vector<uint8_t> rgba(size_t(width_) * height_ * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.get());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("reading the colour back");
  for (size_t i = 0; i < frame.sample_count(); ++i) {
    frame.color[i] = glm::vec3(rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]) / 255.0f;
    frame.triangle[i] = kNoTriangle;
    frame.depth[i] = std::numeric_limits<float>::infinity();
  }
}

}  // namespace rvr::gl

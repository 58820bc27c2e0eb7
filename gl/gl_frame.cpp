#include "gl/gl_frame.h"

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "common/culling.h"
#include "common/error.h"
#include "common/shading.h"
#include "gl/programs.h"
#include "gl/sample_positions.h"

namespace rvr::gl {

namespace {

// Bytes per sample of the draw framebuffer's attachments (RGBA32F, R32UI, R32F, 32-bit depth)
// and of the resolve pass's targets (the same less the depth buffer).
constexpr int64_t kDrawBytesPerSample = 16 + 4 + 4 + 4;
constexpr int64_t kResolveBytesPerSample = 16 + 4 + 4;

template <class T>
size_t bytes_of(const std::vector<T>& v) {
  return v.size() * sizeof(T);
}

}  // namespace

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
      width_(settings.width),
      height_(settings.height),
      spp_(settings.spp),
      background_(scene.background) {
  check_gl_settings(lock, settings);
  const Camera camera = make_camera(scene, settings);
  clip_from_world_ = camera.clip_from_world();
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
  uint64_t texels = 0;
  for (const Texture& t : scene.textures) texels += t.texels.size();
  if (3 * uint64_t(mesh.triangle_count()) > tbo_limit || mesh.vertex_count() > tbo_limit ||
      texels > tbo_limit)
    throw_input_error("gl:llvmpipe: " + std::to_string(mesh.triangle_count()) + " triangles, " +
                      std::to_string(mesh.vertex_count()) + " vertices and " +
                      std::to_string(texels) + " texels: more than a GL texture buffer holds (" +
                      std::to_string(tbo_limit) + " texels)");

  std::vector<uint32_t> kept;
  if (settings.cull_backfaces) kept = kept_triangles(mesh, camera.eye(), true);
  triangles_drawn_ = settings.cull_backfaces ? kept.size() : mesh.triangle_count();
  try {
    upload(scene, settings.cull_backfaces ? &kept : nullptr);
    draw_program_ =
        cached_program(draw_program_sources(settings.shading, shading.lights.size(),
                                            settings.cull_backfaces, !mesh.uvs.empty(), spp_ > 1));
    if (spp_ > 1) resolve_program_ = cached_program(resolve_program_sources());
    glGenVertexArrays(1, &vertex_array_);  // empty: the vertex shader fetches what it needs
    glGenQueries(1, &query_);
    make_targets();
    check_gl("setting up the scene and framebuffers");
    // Warm-up: llvmpipe compiles its shader variants at the first draw that needs them.
    glBindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer_);
    bind_draw_state();
    glDrawArrays(GL_TRIANGLES, 0, triangles_drawn_ ? 3 : 0);
    glFinish();
    check_gl("compiling the shaders");
  } catch (...) {
    release();
    throw;
  }
}

GlFrame::~GlFrame() { release(); }

void GlFrame::release() {
  for (const Buffer& b : buffers_) {
    glDeleteTextures(1, &b.texture);
    glDeleteBuffers(1, &b.buffer);
  }
  buffers_.clear();
  if (!textures_.empty()) glDeleteTextures(GLsizei(textures_.size()), textures_.data());
  textures_.clear();
  glDeleteRenderbuffers(1, &depth_buffer_);
  glDeleteFramebuffers(1, &draw_framebuffer_);
  glDeleteFramebuffers(1, &resolve_framebuffer_);
  glDeleteQueries(1, &query_);
  glDeleteVertexArrays(1, &vertex_array_);
  // The programs stay in cached_program's cache.
  depth_buffer_ = draw_framebuffer_ = resolve_framebuffer_ = query_ = vertex_array_ = 0;
  draw_program_ = resolve_program_ = 0;
  stats_.memory.release(MemoryCategory::SceneGeometry, scene_bytes_);
  stats_.memory.release(MemoryCategory::Framebuffers, framebuffer_bytes_);
  stats_.memory.release(MemoryCategory::Scratch, scratch_bytes_);
  scene_bytes_ = framebuffer_bytes_ = scratch_bytes_ = 0;
}

void GlFrame::add_texture_buffer(int unit, GLenum format, const void* data, size_t bytes) {
  // GL has no empty texture buffer to bind; an empty array gets one zero texel nothing reads.
  static const std::array<uint32_t, 4> kZero{};
  if (bytes == 0) {
    data = kZero.data();
    bytes = sizeof kZero;
  }
  Buffer b;
  glGenBuffers(1, &b.buffer);
  glBindBuffer(GL_TEXTURE_BUFFER, b.buffer);
  glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
  glGenTextures(1, &b.texture);
  glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_BUFFER, b.texture);
  glTexBuffer(GL_TEXTURE_BUFFER, format, b.buffer);
  buffers_.resize(size_t(unit::kCount));
  buffers_[size_t(unit)] = b;
  scene_bytes_ += int64_t(bytes);
  stats_.memory.add(MemoryCategory::SceneGeometry, int64_t(bytes));
}

void GlFrame::upload(const Scene& scene, const std::vector<uint32_t>* kept) {
  const TriangleMesh& mesh = scene.mesh;
  buffers_.resize(size_t(unit::kCount));
  add_texture_buffer(unit::kIndices, GL_R32UI, mesh.indices.data(), bytes_of(mesh.indices));
  add_texture_buffer(unit::kPositions, GL_RGB32F, mesh.positions.data(), bytes_of(mesh.positions));
  add_texture_buffer(unit::kNormals, GL_RGB32F, mesh.normals.data(), bytes_of(mesh.normals));
  add_texture_buffer(unit::kUvs, GL_RG32F, mesh.uvs.data(), bytes_of(mesh.uvs));
  add_texture_buffer(unit::kTriangleMaterials, GL_R32UI, mesh.materials.data(),
                     bytes_of(mesh.materials));
  std::vector<glm::vec4> materials;  // (kd, ns), (ks, texture index)
  for (const Material& m : scene.materials) {
    materials.emplace_back(m.kd, m.ns);
    materials.emplace_back(m.ks, float(m.kd_texture));
  }
  add_texture_buffer(unit::kMaterials, GL_RGBA32F, materials.data(), bytes_of(materials));
  std::vector<glm::ivec4> table;  // (first texel, width, height, 0)
  std::vector<glm::vec3> texels;
  for (const Texture& t : scene.textures) {
    table.emplace_back(int(texels.size()), t.width, t.height, 0);
    texels.insert(texels.end(), t.texels.begin(), t.texels.end());
  }
  add_texture_buffer(unit::kTextureTable, GL_RGBA32I, table.data(), bytes_of(table));
  add_texture_buffer(unit::kTexels, GL_RGB32F, texels.data(), bytes_of(texels));
  add_texture_buffer(unit::kKept, GL_R32UI, kept ? kept->data() : nullptr,
                     kept ? bytes_of(*kept) : 0);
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
      GLuint texture = 0;
      glGenTextures(1, &texture);
      textures_.push_back(texture);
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
  glGenFramebuffers(1, &draw_framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer_);
  attach(spp_ > 1 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D, width_, height_, spp_);
  glGenRenderbuffers(1, &depth_buffer_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_buffer_);
  if (spp_ > 1)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, spp_, GL_DEPTH_COMPONENT32F, width_, height_);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width_, height_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_buffer_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw_input_error("gl:llvmpipe: llvmpipe cannot make the " + std::to_string(spp_) +
                      "-sample framebuffer");
  framebuffer_bytes_ = samples * kDrawBytesPerSample;
  stats_.memory.add(MemoryCategory::Framebuffers, framebuffer_bytes_);

  // The resolve pass's targets: one texel per sample, (x * spp + s, y).
  if (spp_ > 1) {
    glGenFramebuffers(1, &resolve_framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_framebuffer_);
    attach(GL_TEXTURE_2D, width_ * spp_, height_, 1);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw_input_error("gl:llvmpipe: llvmpipe cannot make the resolve pass's framebuffer");
    scratch_bytes_ = samples * kResolveBytesPerSample;
    stats_.memory.add(MemoryCategory::Scratch, scratch_bytes_);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void GlFrame::set_uniforms() {
  const ShadingContext& shading = shading_;
  const GLuint p = draw_program_;
  auto at = [p](const char* name) { return glGetUniformLocation(p, name); };
  // glm is column-major, as GL.
  glProgramUniformMatrix4fv(p, at("clip_from_world"), 1, GL_FALSE, &clip_from_world_[0][0]);
  glProgramUniform3fv(p, at("eye"), 1, &shading.eye[0]);
  glProgramUniform3fv(p, at("ambient"), 1, &shading.ambient[0]);
  glProgramUniform1f(p, at("depth_lo"), shading.depth_lo);
  glProgramUniform1f(p, at("depth_hi"), shading.depth_hi);
  glProgramUniform2f(p, at("viewport_size"), float(width_), float(height_));
  glProgramUniform3fv(p, at("ray_forward"), 1, &ray_forward_[0]);
  glProgramUniform3fv(p, at("ray_right"), 1, &ray_right_[0]);
  glProgramUniform3fv(p, at("ray_up"), 1, &ray_up_[0]);
  std::vector<GLint> is_point;
  std::vector<glm::vec3> position, direction, color;
  std::vector<float> intensity;
  for (const Light& light : shading.lights) {
    is_point.push_back(light.type == Light::Type::Point ? 1 : 0);
    position.push_back(light.position);
    direction.push_back(light.direction);
    color.push_back(light.color);
    intensity.push_back(light.intensity);
  }
  const GLsizei n = GLsizei(shading.lights.size());
  glProgramUniform1iv(p, at("light_is_point"), n, is_point.data());
  glProgramUniform3fv(p, at("light_position"), n, &position[0][0]);
  glProgramUniform3fv(p, at("light_direction"), n, &direction[0][0]);
  glProgramUniform3fv(p, at("light_color"), n, &color[0][0]);
  glProgramUniform1fv(p, at("light_intensity"), n, intensity.data());
}

void GlFrame::bind_draw_state() {
  for (int u = 0; u < unit::kCount; ++u) {
    glActiveTexture(GLenum(GL_TEXTURE0 + u));
    glBindTexture(GL_TEXTURE_BUFFER, buffers_[size_t(u)].texture);
  }
  glViewport(0, 0, width_, height_);
  glUseProgram(draw_program_);
  set_uniforms();
  glBindVertexArray(vertex_array_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);  // the nearest wins; the first drawn of equal depths, as in raster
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
  glBindFramebuffer(GL_FRAMEBUFFER, draw_framebuffer_);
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
  glBeginQuery(GL_SAMPLES_PASSED, query_);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(3 * triangles_drawn_));
  glEndQuery(GL_SAMPLES_PASSED);
  glFinish();
  GLuint passed = 0;  // libOSMesa exports no glGetQueryObjectui64v; 2^32 samples is plenty
  glGetQueryObjectuiv(query_, GL_QUERY_RESULT, &passed);
  samples_passed_ = passed;
  check_gl("drawing");
}

void GlFrame::read(Frame& frame) {
  frame.resize_for_overwrite(width_, height_, spp_, false, &stats_.memory);
  GLuint source = draw_framebuffer_;
  if (spp_ > 1) {
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_framebuffer_);
    glViewport(0, 0, width_ * spp_, height_);
    glUseProgram(resolve_program_);
    glProgramUniform1i(resolve_program_, glGetUniformLocation(resolve_program_, "spp"), spp_);
    for (int a = 0; a < 3; ++a) {
      glActiveTexture(GLenum(GL_TEXTURE0 + a));
      glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, textures_[size_t(a)]);
    }
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_SAMPLE_SHADING);
    glBindVertexArray(vertex_array_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    source = resolve_framebuffer_;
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

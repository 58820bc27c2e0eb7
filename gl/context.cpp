// SPDX-License-Identifier: Apache-2.0
#include "gl/context.h"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "common/util/error.h"
#include "gl/gl_api.h"

namespace rvr::gl {

namespace {

std::mutex& context_mutex() {
  static std::mutex mutex;
  return mutex;
}

struct Context {
  OSMesaContext context = nullptr;
  unsigned char pixel[4] = {};  // OSMesa's own colour buffer: 1x1, everything draws into FBOs
  ContextInfo info;
};

int read_lp_num_threads() {
  const char* value = std::getenv("LP_NUM_THREADS");
  return value ? std::atoi(value) : -1;
}

std::unique_ptr<Context> create_context(int threads) {
  if (!std::getenv("LP_NUM_THREADS") && threads != 0)
    setenv("LP_NUM_THREADS", std::to_string(lp_num_threads_for(threads)).c_str(), 1);
  // OSMesa picks its gallium driver from GALLIUM_DRIVER; llvmpipe is what this renderer is.
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            4,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            5,
                            0};
  auto c = std::make_unique<Context>();
  c->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!c->context)
    throw_input_error("gl:llvmpipe: OSMesa cannot create an OpenGL 4.5 core context");
  if (!OSMesaMakeCurrent(c->context, c->pixel, GL_UNSIGNED_BYTE, 1, 1))
    throw_input_error("gl:llvmpipe: OSMesa cannot make its context current");
  c->info.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  c->info.version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  if (c->info.renderer.find("llvmpipe") == std::string::npos)
    throw_input_error("gl:llvmpipe: OSMesa runs on '" + c->info.renderer +
                      "', not llvmpipe (is GALLIUM_DRIVER set to another driver?)");
  c->info.lp_num_threads = read_lp_num_threads();
  glGetIntegerv(GL_MAX_SAMPLES, &c->info.max_samples);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &c->info.max_texture_size);
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &c->info.max_texture_buffer_size);
  return c;
}

// Created under the mutex, on first use; lives until the process ends.
Context* the_context = nullptr;

}  // namespace

int lp_num_threads_for(int threads) { return threads == 1 ? 0 : threads; }

ContextLock::ContextLock(int threads) : lock_(context_mutex()) {
  if (!the_context) the_context = create_context(threads).release();
  if (!OSMesaMakeCurrent(the_context->context, the_context->pixel, GL_UNSIGNED_BYTE, 1, 1))
    throw_input_error("gl:llvmpipe: OSMesa cannot make its context current");
}

ContextLock::~ContextLock() {
  glFinish();  // nothing of this render left running when the next thread takes the context
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
}

const ContextInfo& ContextLock::info() const { return the_context->info; }

void check_gl(const char* what) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return;
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%04x", unsigned(error));
  throw_input_error(std::string("gl:llvmpipe: OpenGL error ") + hex + " while " + what);
}

}  // namespace rvr::gl

// SPDX-License-Identifier: Apache-2.0
#pragma once
// The one OSMesa context of a process, on Mesa's llvmpipe. OSMesa keeps one gallium screen per
// process and llvmpipe reads LP_NUM_THREADS once, when that screen is made: the first render
// decides the thread count for the rest of the process (see gl_context's comment).
//
// A context is current on one thread at a time, so every use goes through a ContextLock: it
// holds the process-wide mutex and makes the context current on the calling thread.
#include <mutex>
#include <string>

namespace rvr::gl {

struct ContextInfo {
  std::string renderer;      // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version;       // GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
  int lp_num_threads = -1;   // LP_NUM_THREADS as llvmpipe read it; -1 when unset (one per core)
  int max_samples = 0;       // GL_MAX_SAMPLES
  int max_texture_size = 0;  // GL_MAX_TEXTURE_SIZE (and of a renderbuffer)
  int max_texture_buffer_size = 0;  // GL_MAX_TEXTURE_BUFFER_SIZE, in texels
};

// LP_NUM_THREADS for RenderSettings::threads, used when the environment does not set it:
// 0 (every core) leaves llvmpipe's default, one worker per core; 1 (the calling thread only)
// is LP_NUM_THREADS=0, llvmpipe rasterising on the calling thread; n > 1 is n workers.
// Returns nothing to set for 0.
int lp_num_threads_for(int threads);

class ContextLock {
 public:
  // Creates the context on first use (setting LP_NUM_THREADS from `threads` unless the
  // environment has it), then makes it current. Throws InputError when OSMesa cannot make a
  // 4.5 core context on llvmpipe.
  explicit ContextLock(int threads);
  ~ContextLock();
  ContextLock(const ContextLock&) = delete;
  ContextLock& operator=(const ContextLock&) = delete;

  const ContextInfo& info() const;

 private:
  std::unique_lock<std::mutex> lock_;
};

// Throws InputError naming `what` when GL has recorded an error.
void check_gl(const char* what);

}  // namespace rvr::gl

// SPDX-License-Identifier: Apache-2.0
#pragma once
// gl:llvmpipe, the witness: the same scene, camera and samples through a real OpenGL pipeline,
// Mesa's llvmpipe through OSMesa. Camera::clip_from_world()'s clip positions, computed as
// raster:tiled computes them and uploaded (gl_frame.cpp), and our viewport (programs.h),
// samples at pixel centres (spp 1) or at our 4-sample pattern, which is llvmpipe's
// (sample_positions.h); every shading mode, in GLSL written from common/shading/shading.h.
//
// Refuses with InputError: shadows, deferred shading, the cost view, wireframes, spp 16 (and
// any count whose positions GL does not share), streams.
//
// Stats: build = upload + compile + framebuffers + warm-up draw; render = clear + draw +
// glFinish. Counters: samples, triangles_in, triangles_culled, depth_tests_passed (GL's
// GL_SAMPLES_PASSED). Text: gl_renderer, gl_version, lp_num_threads. Memory: the texture
// buffers under scene geometry, the attachments under framebuffers, the resolve targets under
// scratch, besides the Frame.
//
// Threads: llvmpipe reads LP_NUM_THREADS once per process, when the first render makes the
// context; that render's RenderSettings::threads sets it (gl/context.h: 0 every core, 1 the
// calling thread, n workers) unless the environment already does. Later renders use the
// process's count, whatever they ask; stats' lp_num_threads says which.
#include <memory>

#include "common/render/renderer.h"

namespace rvr::gl {

inline constexpr const char* kRendererName = "gl:llvmpipe";

std::unique_ptr<Renderer> make_gl_renderer();

}  // namespace rvr::gl

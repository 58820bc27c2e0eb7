// SPDX-License-Identifier: Apache-2.0
#pragma once
// The GLSL of gl:llvmpipe, written from common/shading/shading.h's contract, and its compilation.
//
//  draw:    glDrawArrays(GL_TRIANGLES, 0, 3 * n) with no vertex arrays: the vertex shader
//           fetches corner gl_VertexID % 3 of triangle gl_VertexID / 3 from texture buffers
//           (its clip position computed on the CPU as raster:tiled computes it: GL's own
//           matrix product rounds otherwise), so gl_PrimitiveID is the triangle's index (through
//           the kept list when culling) and a one-hot attribute per corner, interpolated
//           perspective-correctly, gives the hit's barycentrics (b1, b2) at the pixel centre; with
//           several samples per pixel, the ray through each sample does (see draw_program_sources).
//           The fragment shader then is shade() in GLSL: it reads the triangle's attributes by id,
//           as shade() reads a Triangle for a Hit.
//  resolve: for spp > 1, one full-screen pass copying sample s of pixel (x, y) of the
//           multisample attachments to texel (x * spp + s, y), Frame's sample order.
//
// Viewport: our raster y points down (row 0 at the top); GL's window y points up. The vertex
// shader negates clip y, which makes GL's viewport transform ours, y = -ndc_y * height / 2 +
// height / 2 (llvmpipe's one fused multiply-add where the CPU has FMA, Camera's everywhere;
// with the guard band g, clip x and y divided by g and a viewport g times the image, the same
// sum: GlFrame::guard_band_): GL's window row 0 is then our top row, so nothing is flipped on
// readback, and GL's fill rule and sample positions, which GL states in window coordinates,
// land where ours are (tests/gl/test_gl_renderer.cpp checks both).
#include <string>

#include "common/scene/scene.h"
#include "common/shading/shading.h"
#include "gl/gl_api.h"

namespace rvr::gl {

// Texture units (and texture-buffer bindings) the draw program reads.
namespace unit {
inline constexpr int kIndices = 0;            // R32UI, 3 per triangle
inline constexpr int kPositions = 1;          // RGB32F per vertex
inline constexpr int kNormals = 2;            // RGB32F per vertex
inline constexpr int kUvs = 3;                // RG32F per vertex (one zero texel when none)
inline constexpr int kTriangleMaterials = 4;  // R32UI per triangle
inline constexpr int kMaterials = 5;          // RGBA32F, 2 per material: (kd, ns), (ks, texture)
inline constexpr int kTextureTable = 6;       // RGBA32I per texture: (first texel, width, height)
inline constexpr int kKept = 7;               // R32UI: the ids drawn when culling
inline constexpr int kTexels = 8;             // RGB32F: every texture's texels, one after another
inline constexpr int kClipPositions = 9;      // RGBA32F per vertex: x/g, y/g, z, w of clip
inline constexpr int kCount = 10;
}  // namespace unit

// Colour attachments of the draw framebuffer (and of the resolve pass's output).
inline constexpr int kColorAttachment = 0;     // RGBA32F: linear RGB
inline constexpr int kTriangleAttachment = 1;  // R32UI: triangle id, kNoTriangle on a miss
inline constexpr int kDepthAttachment = 2;     // R32F: view depth, +inf on a miss

// The largest light count the draw program takes in uniforms.
inline constexpr size_t kMaxLights = 64;

struct ProgramSources {
  std::string vertex, fragment;
};
// `light_count` lights (make_shading_context gives at least the headlight); `has_uvs`: the
// mesh has texture coordinates (otherwise the uv buffer holds one zero texel, the (0, 0) a
// Triangle has then). `sample_rays` (spp > 1): the fragment shader finds each sample's hit
// from the ray through the sample (floor(gl_FragCoord) + gl_SamplePosition) instead of GL's
// interpolation, since llvmpipe (Mesa 22.3) interpolates inputs at the pixel centre even
// when shading per sample (measured: tests/gl/test_gl_renderer.cpp's
// GlSamples.EachSampleIsShadedAtItsOwnPosition fails without this).
ProgramSources draw_program_sources(ShadingMode mode, size_t light_count, bool culling,
                                    bool has_uvs, bool sample_rays);
ProgramSources resolve_program_sources();
// The application program (gl/app_frame.h): Phong, colour only, from vertex arrays.
ProgramSources application_program_sources(size_t light_count, bool has_uvs);

// The shading contract's uniforms of either program: eye, ambient, the depth view's range,
// the lights.
void set_shading_uniforms(GLuint program, const ShadingContext& shading);

// Compiles and links; throws InputError with GL's log when either fails.
GLuint link_program(const ProgramSources& sources);

// The program for these sources, linked on first use and kept for the process: llvmpipe
// compiles each program's machine code at its first draw (tens of milliseconds), and keeps it
// with the program, so a render that reuses the program skips that. Under the ContextLock
// only; the caller must not delete it.
GLuint cached_program(const ProgramSources& sources);

}  // namespace rvr::gl

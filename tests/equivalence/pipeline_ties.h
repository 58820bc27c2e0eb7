// SPDX-License-Identifier: Apache-2.0
#pragma once
// Why two pipelines that both snap vertices to 1/256 pixel and fill by the top-left rule
// (raster:tiled and gl:llvmpipe) may still see different triangles at a sample, and proof
// that a mismatch is one of those. rvr compare explains such a mismatch only as "within
// 1/128 pixel of an edge"; this names the rule of llvmpipe's that allows it:
//
//   - ViewportClip: llvmpipe clips every triangle at the viewport (no guard band:
//     lp_context.c, draw_set_driver_clipping(..., guard_band_xy false)), raster:tiled only
//     beyond its 8192-pixel guard band. An edge with an end outside the viewport is drawn by
//     GL from its snapped inner end to a snapped new vertex on the border, by raster:tiled to
//     its snapped outer end: two segments each within the snap's reach (kSnapReachPixels) of
//     the exact edge, so they can give a sample to different sides only within that reach.
//   - RoundingBoundary: an end of the edge lies, in raster:tiled's float arithmetic, within
//     kRoundingSlackSteps float steps of a half fixed unit, where GL's own float arithmetic
//     may round it to the neighbouring position; again only samples within the snap's reach
//     of that edge can change sides. The witness takes raster:tiled's clip positions
//     (gl/gl_frame.cpp) and raster:tiled maps them to the viewport as llvmpipe does with FMA
//     (Camera::raster_x_from_ndc), so where gl_rounds_vertices_alike() the suite allows no
//     such tie: only a CPU without FMA (llvmpipe's viewport then rounds the product first)
//     still needs the rule.
//   - DepthPrecision: both triangles reach the sample (it lies inside each exact triangle or
//     within the snap's reach of it, so either pipeline may cover it with both), and their
//     planes' view depths there differ by at most kDepthSteps float steps of that depth. Both
//     pipelines' depth tests compare the view depth in float (gl/'s fragment shader writes
//     it, scaled by a power of two, as the fragment's depth), each interpolated in its own
//     arithmetic, and a tie goes to the triangle drawn first. The bunny's folds (two
//     triangles on one side of the edge they share, meeting at one depth along it) tie so.
#include <cstdint>
#include <glm/glm.hpp>
#include <string_view>

#include "common/scene/scene.h"
#include "common/view/camera.h"

namespace rvr::equivalence {

enum class PipelineTie : uint8_t { None, ViewportClip, RoundingBoundary, DepthPrecision };
std::string_view to_string(PipelineTie tie);

// How near a half fixed unit a coordinate must be, in steps of a float of its size (in
// fixed units: 2^-8 unit from 128 to 256 pixels), for GL's float arithmetic to round it the
// other way. The suite's rounding-boundary mismatches lay 0 to 2 steps from it when the
// witness multiplied its own clip positions and raster:tiled did not fuse its viewport.
inline constexpr int kRoundingSlackSteps = 4;

// Whether gl:llvmpipe computes every vertex's window position bit for bit as raster:tiled
// does: given raster:tiled's clip positions, llvmpipe divides as it does, and its viewport's
// llvm.fmuladd is one fused multiply-add where LLVM targets a CPU with FMA (checked on x86:
// elsewhere unverified, so false).
bool gl_rounds_vertices_alike();

// How many float steps of the view depth apart two triangles' depths may still tie: each
// pipeline interpolates the depth from its own vertices in float, whose plane equation,
// evaluated hundreds of pixels from where it was set up, loses several steps. Measured, not
// derived: the suite's two depth-precision ties are 11.6 and 12.8 steps apart.
inline constexpr double kDepthSteps = 16.0;

// A world point's raster position as raster:tiled computes it in float before snapping
// (raster/setup.cpp: the camera's float matrix, 1 / w, raster_from_ndc).
glm::vec2 float_raster(const Camera& camera, glm::vec3 world);

// Whether such a raster coordinate (pixels) lies within kRoundingSlackSteps float steps of a
// half fixed unit.
bool near_rounding_boundary(float raster);

// The first rule above that allows raster:tiled to see triangle `ia` and gl:llvmpipe `ib`
// (either may be kNoTriangle) at raster point `sample`, or None. For views the near plane
// cuts nothing (GL clips it in clip space, raster:tiled in view space).
PipelineTie pipeline_tie(const Camera& camera, const Scene& scene, glm::dvec2 sample, uint32_t ia,
                         uint32_t ib);

}  // namespace rvr::equivalence

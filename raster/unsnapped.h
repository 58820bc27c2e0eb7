// SPDX-License-Identifier: Apache-2.0
#pragma once
// Interpolation on the unsnapped triangle. Coverage is decided on the snapped vertices (exact
// integer edge functions, the top-left rule: raster/setup.h), but a vertex moves by up to
// 1/512 pixel when snapped, and weights taken from the snapped triangle (e_i / area) move
// depth and attributes with it: on a surface seen at a grazing angle, depth by percents.
// Real pipelines do the same split: llvmpipe's lp_setup decides coverage in fixed point and
// computes its interpolation planes from the float vertex positions.
//
// No sample position is needed for it: the unsnapped barycentrics l_i are affine functions
// on the screen, and so is every combination of the snapped edge values e_j, so
//     l_i(p) = sum_j m_ij e_j(p) / area,   m_ij = l_i(V_j),
// the unsnapped triangle's barycentrics at the snapped vertex V_j (near the identity). The
// traversals keep passing their exact e_j; every variant gets the same bits.
#include <cstdint>

#include "raster/setup.h"

namespace rvr::raster {

struct UnsnappedWeights {
  float m[3][3];        // l_i = sum_j m[i][j] * e_j, in units of the snapped area
  float inv_w[3];       // the vertices' 1 / view depth (SetupTriangle::inv_w)
  float min_inv_depth;  // half the least inv_w: extrapolated depth stays within twice the
                        //   farthest vertex's (raster/fragment.h)
};

// From a setup's snapped vertices and residuals. Where the unsnapped triangle has no area,
// or snapping changed it beyond recognition (some |m_ij| > kMaxUnsnappedWeight: float
// rounding of the sums would then swamp them), the snapped weights: m is the identity.
inline constexpr float kMaxUnsnappedWeight = 1024.0f;
UnsnappedWeights unsnapped_weights(const SetupTriangle& t);

}  // namespace rvr::raster

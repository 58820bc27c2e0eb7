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
//
// What a fragment needs is q_i = l_i / w_i (raster/fragment.h), so each row of m comes
// scaled by its vertex's 1 / w: q_i = sum_j (m_ij / w_i) e_j, three products a weight where
// l_i and then q_i took four. And sum_i l_i needs no sum at all: each column of m sums to 1
// (barycentrics at a point), so sum_i l_i = e_0 + e_1 + e_2, the snapped area, exactly.
// All of it may carry one common factor s > 0 (q_i and sum_i l_i alike): barycentrics
// q_i / sum(q) and depth sum(l) / sum(q) do not see it, and unsnapped_weights takes the
// unsnapped triangle's area for it, which spares a division.
#include <cstdint>

#include "raster/setup.h"

namespace rvr::raster {

struct UnsnappedWeights {
  float q[3][3];      // s q_i = sum_j q[i][j] * e_j: s m_ij / w_i, rounded once from double
  float area;         // s times the snapped area, e_0 + e_1 + e_2 (s sum_i l_i)
  float least_sum_q;  // area * half the least 1 / w: extrapolated depth stays within twice
                      //   the farthest vertex's (raster/fragment.h)
};

// From a setup's snapped vertices and residuals. Where the unsnapped triangle has no area,
// or snapping changed it beyond recognition (some |m_ij| > kMaxUnsnappedWeight: float
// rounding of the sums would then swamp them), the snapped weights: m is the identity.
inline constexpr double kMaxUnsnappedWeight = 1024.0;
UnsnappedWeights unsnapped_weights(const SetupTriangle& t);

}  // namespace rvr::raster

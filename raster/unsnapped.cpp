// SPDX-License-Identifier: Apache-2.0
#include "raster/unsnapped.h"

#include <algorithm>
#include <cmath>

namespace rvr::raster {

UnsnappedWeights unsnapped_weights(const SetupTriangle& t) {
  // d_k = U_k - V_k, what the snap took off vertex k, in fixed units
  constexpr double kFixedPerResidual = 1.0 / double(kResidualScale);
  double dx[3], dy[3];
  for (int k = 0; k < 3; ++k) {
    dx[k] = double(t.residual_x[k]) * kFixedPerResidual;
    dy[k] = double(t.residual_y[k]) * kFixedPerResidual;
  }
  // U's edge opposite vertex i, from U_j to U_k (make_edges' orientation): the snapped edge,
  // exact in integers, plus what the snap took off its ends
  double ex[3], ey[3];
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    ex[i] = double(int64_t(t.x[k]) - t.x[j]) + (dx[k] - dx[j]);
    ey[i] = double(int64_t(t.y[k]) - t.y[j]) + (dy[k] - dy[j]);
  }
  // U's barycentric l_i is affine with gradient (-ey_i, ex_i) / area_U, and l_i(U_j) is 1
  // where i == j, else 0; so at V_j = U_j - d_j
  //     m_ij = l_i(V_j) = [i == j] + (ey_i dx_j - ex_i dy_j) / area_U.
  // Every weight is kept times |area_U|: the q_i and their sum scale alike, so barycentrics
  // do not change, and depth = area / sum(q_i) takes |area_U| * area. No division, then.
  const double area_u = ey[0] * ex[2] - ex[0] * ey[2];
  const double sign = area_u < 0.0 ? -1.0 : 1.0, scale = std::abs(area_u);
  double scaled_m[3][3];  // |area_U| * m_ij
  double largest = 0.0;   // of the |m_ij|, times |area_U|: one test, no branch per weight
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      scaled_m[i][j] = sign * ((i == j ? area_u : 0.0) + (ey[i] * dx[j] - ex[i] * dy[j]));
      largest = std::max(largest, std::abs(scaled_m[i][j]));
    }
  const bool recognisable = scale > 0.0 && largest <= kMaxUnsnappedWeight * scale;
  const double area = double(twice_signed_area(t.x, t.y));  // > 0: oriented
  UnsnappedWeights w;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      w.q[i][j] = float((recognisable ? scaled_m[i][j] : (i == j ? 1.0 : 0.0)) * t.inv_w[i]);
  w.area = float(recognisable ? area * scale : area);  // else m is the identity
  const float least = t.inv_w[0] < t.inv_w[1] ? t.inv_w[0] : t.inv_w[1];
  w.least_sum_q = w.area * (0.5f * (least < t.inv_w[2] ? least : t.inv_w[2]));
  return w;
}

}  // namespace rvr::raster

// SPDX-License-Identifier: Apache-2.0
#include "raster/unsnapped.h"

#include <cmath>

namespace rvr::raster {

UnsnappedWeights unsnapped_weights(const SetupTriangle& t) {
  UnsnappedWeights w;
  for (int i = 0; i < 3; ++i) {
    w.inv_w[i] = t.inv_w[i];
    for (int j = 0; j < 3; ++j) w.m[i][j] = i == j ? 1.0f : 0.0f;
  }
  const float least = t.inv_w[0] < t.inv_w[1] ? t.inv_w[0] : t.inv_w[1];
  w.min_inv_depth = 0.5f * (least < t.inv_w[2] ? least : t.inv_w[2]);
  // the unsnapped vertices U and the snapped ones V, in fixed units, in double: exact
  double ux[3], uy[3];
  for (int k = 0; k < 3; ++k) {
    ux[k] = double(t.x[k]) + double(t.residual_x[k]) / kResidualScale;
    uy[k] = double(t.y[k]) + double(t.residual_y[k]) / kResidualScale;
  }
  // U's edge function opposite vertex i (make_edges' orientation), at point (px, py)
  auto edge = [&](int i, double px, double py) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    return (ux[k] - ux[j]) * (py - uy[j]) - (uy[k] - uy[j]) * (px - ux[j]);
  };
  const double area = edge(0, ux[0], uy[0]);
  if (!(std::abs(area) > 0.0)) return w;
  const double inv_area = 1.0 / area;
  float m[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double l = edge(i, double(t.x[j]), double(t.y[j])) * inv_area;
      if (!(std::abs(l) <= kMaxUnsnappedWeight)) return w;
      m[i][j] = float(l);
    }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) w.m[i][j] = m[i][j];
  return w;
}

}  // namespace rvr::raster

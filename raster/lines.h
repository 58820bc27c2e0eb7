// SPDX-License-Identifier: Apache-2.0
#pragma once
// Lines between pixel centres, three ways (the lecture's progression, tinyrenderer's lesson 1):
//   naive      y = y0 + slope * (x - x0) per column: leaves gaps on steep lines (the lesson);
//   dda        step the major axis by one pixel, add the slope to the minor axis once a step,
//              in floating point (Digital Differential Analyzer: the lecture's y += m, no
//              multiply in the loop);
//   bresenham  the same steps with an integer error term only (Bresenham, "Algorithm for
//              computer control of a digital plotter", IBM Systems Journal 1965), all eight
//              octants: one pixel per major-axis step, within half a pixel of the ideal line,
//              both endpoints included, and the same set of pixels whichever end it starts
//              from (the endpoints are put in a canonical order first, so ties break alike).
// plot(x, y) is called once per pixel; callers clip to the screen. The arithmetic on the line's
// values (the coordinates, slope and error term) is done in Real (naive, DDA) or Int
// (Bresenham), double and int unless a caller counts the operations with a type of its own
// (app/viz/counted_number.h); the loop counter and the end points' differences, alike in
// all three, are plain int.
#include <cmath>
#include <cstdlib>
#include <glm/glm.hpp>
#include <utility>
#include <vector>

#include "common/render/renderer.h"

namespace rvr::raster {

// The pixel nearest a coordinate; halves round away from zero.
inline int round_to_pixel(double v) { return int(std::lround(v)); }

template <class Real = double, class Plot>
void draw_line_naive(glm::ivec2 a, glm::ivec2 b, Plot&& plot) {
  if (a.x == b.x) {  // vertical: the slope is infinite, so walk y instead
    if (a.y > b.y) std::swap(a, b);
    for (int y = a.y; y <= b.y; ++y) plot(a.x, y);
    return;
  }
  if (a.x > b.x) std::swap(a, b);  // always left to right
  const Real x0 = Real(a.x), y0 = Real(a.y);
  const Real slope = Real(b.y - a.y) / Real(b.x - a.x);
  for (int x = a.x; x <= b.x; ++x)  // one pixel per column: steep lines get gaps
    plot(x, round_to_pixel(y0 + slope * (Real(x) - x0)));
}

template <class Real = double, class Plot>
void draw_line_dda(glm::ivec2 a, glm::ivec2 b, Plot&& plot) {
  const int dx = b.x - a.x, dy = b.y - a.y;
  const int steps = std::max(std::abs(dx), std::abs(dy));  // one pixel per major-axis step
  if (steps == 0) {
    plot(a.x, a.y);
    return;
  }
  // The major axis moves one pixel a step, with the loop; the minor axis by the slope (at
  // most one pixel), one addition a step.
  const bool steep = std::abs(dy) > std::abs(dx);
  const int major_step = (steep ? dy : dx) > 0 ? 1 : -1;
  const Real slope = Real(steep ? dx : dy) / Real(steps);
  Real minor = Real(steep ? a.x : a.y);
  int major = steep ? a.y : a.x;
  for (int i = 0; i <= steps; ++i, major += major_step) {
    const int m = round_to_pixel(minor);
    if (steep)
      plot(m, major);
    else
      plot(major, m);
    minor += slope;  // y += m
  }
}

template <class Int = int, class Plot>
void draw_line_bresenham(glm::ivec2 a, glm::ivec2 b, Plot&& plot) {
  const bool steep = std::abs(b.y - a.y) > std::abs(b.x - a.x);
  // Work in the x-major frame: transpose steep lines (octants 2, 3, 6, 7 -> 1, 0, 5, 4).
  if (steep) {
    std::swap(a.x, a.y);
    std::swap(b.x, b.y);
  }
  // Canonical order, left to right: the pixel set does not depend on which end came first
  // (octants 3, 4, 5, 6 -> 7, 0, 1, 2 by symmetry).
  if (a.x > b.x) std::swap(a, b);
  const Int dx = Int(b.x - a.x);            // >= 0, the major axis
  const Int dy = Int(std::abs(b.y - a.y));  // 0 <= dy <= dx
  const Int step_y = Int(b.y >= a.y ? 1 : -1);
  // error = 2 * dx * (distance of the ideal line above the current pixel's centre - 1/2),
  // kept in integers; stepping x adds 2 dy, stepping y subtracts 2 dx.
  const Int two_dx = dx + dx, two_dy = dy + dy;
  Int error = two_dy - dx;
  Int y = Int(a.y);
  for (int x = a.x; x <= b.x; ++x) {
    if (steep)
      plot(int(y), x);
    else
      plot(x, int(y));
    if (error > Int(0)) {  // the ideal line passed the half-way point: step the minor axis
      y += step_y;
      error -= two_dx;
    }
    error += two_dy;
  }
}

template <class Plot>
void draw_line(LineAlgorithm algorithm, glm::ivec2 a, glm::ivec2 b, Plot&& plot) {
  switch (algorithm) {
    case LineAlgorithm::Naive: draw_line_naive(a, b, plot); break;
    case LineAlgorithm::Dda: draw_line_dda(a, b, plot); break;
    case LineAlgorithm::Bresenham: draw_line_bresenham(a, b, plot); break;
    case LineAlgorithm::None: break;
  }
}

// The pixels of one line, in drawing order (for tests and teaching).
std::vector<glm::ivec2> line_pixels(LineAlgorithm algorithm, glm::ivec2 a, glm::ivec2 b);

}  // namespace rvr::raster

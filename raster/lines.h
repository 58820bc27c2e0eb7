// SPDX-License-Identifier: Apache-2.0
#pragma once
// Lines between pixel centres, three ways (the lecture's progression, tinyrenderer's lesson 1):
//   naive      y = y0 + slope * (x - x0) per column: leaves gaps on steep lines (the lesson);
//   dda        step the major axis by one pixel, the minor axis by the slope, in floating point
//              (Digital Differential Analyzer);
//   bresenham  the same steps with an integer error term only (Bresenham, "Algorithm for
//              computer control of a digital plotter", IBM Systems Journal 1965), all eight
//              octants: one pixel per major-axis step, within half a pixel of the ideal line,
//              both endpoints included, and the same set of pixels whichever end it starts
//              from (the endpoints are put in a canonical order first, so ties break alike).
// plot(x, y) is called once per pixel; callers clip to the screen.
#include <cmath>
#include <cstdlib>
#include <glm/glm.hpp>
#include <utility>
#include <vector>

#include "common/render/renderer.h"

namespace rvr::raster {

template <class Plot>
void draw_line_naive(glm::ivec2 a, glm::ivec2 b, Plot&& plot) {
  if (a.x == b.x) {  // vertical: the slope is infinite, so walk y instead
    if (a.y > b.y) std::swap(a, b);
    for (int y = a.y; y <= b.y; ++y) plot(a.x, y);
    return;
  }
  if (a.x > b.x) std::swap(a, b);  // always left to right
  const double slope = double(b.y - a.y) / double(b.x - a.x);
  for (int x = a.x; x <= b.x; ++x)  // one pixel per column: steep lines get gaps
    plot(x, int(std::lround(a.y + slope * (x - a.x))));
}

template <class Plot>
void draw_line_dda(glm::ivec2 a, glm::ivec2 b, Plot&& plot) {
  const int dx = b.x - a.x, dy = b.y - a.y;
  const int steps = std::max(std::abs(dx), std::abs(dy));  // one pixel per major-axis step
  if (steps == 0) {
    plot(a.x, a.y);
    return;
  }
  const double step_x = double(dx) / steps, step_y = double(dy) / steps;  // one is +-1
  for (int i = 0; i <= steps; ++i)  // position from i (not accumulated): the end lands exactly
    plot(int(std::lround(a.x + step_x * i)), int(std::lround(a.y + step_y * i)));
}

template <class Plot>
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
  const int dx = b.x - a.x;            // >= 0, the major axis
  const int dy = std::abs(b.y - a.y);  // 0 <= dy <= dx
  const int step_y = b.y >= a.y ? 1 : -1;
  // error = 2 * dx * (distance of the ideal line above the current pixel's centre - 1/2),
  // kept in integers; stepping x adds 2 dy, stepping y subtracts 2 dx.
  int error = 2 * dy - dx;
  int y = a.y;
  for (int x = a.x; x <= b.x; ++x) {
    if (steep)
      plot(y, x);
    else
      plot(x, y);
    if (error > 0) {  // the ideal line passed the half-way point: step the minor axis
      y += step_y;
      error -= 2 * dx;
    }
    error += 2 * dy;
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

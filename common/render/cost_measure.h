// SPDX-License-Identifier: Apache-2.0
#pragma once
// What Frame::cost counts per sample when RenderSettings::collect_cost is set: one quantity,
// chosen by RenderSettings::cost_measure, each with the meaning of its counter in stats.h, so
// that a frame's cost summed over its samples is that counter's total (tests check it).
//
//   tests   ray-triangle tests of the sample's rays, camera and shadow (raycast:brute, grid)
//   cells   grid cells its rays visited (raycast:grid)
//   time    nanoseconds: its tile's render time shared out over the tile's samples
//           (raycast:embree, where Embree reports nothing finer); not deterministic
//   depth   depth tests, i.e. fragments: one per triangle covering the sample (raster:*)
//   shaded  times the sample was shaded: overdraw under forward shading, 1 deferred (raster:*)
//   edges   edge-function values computed for it (raster:*): every sample of the screen per
//           triangle for raster:full, of the box for bbox; a scan line's setup is booked to
//           the row's first column; raster:tiled's block tests (two values per edge tested,
//           up to the edge that rejects the block) are spread evenly over the samples of the
//           block tested
#include <initializer_list>
#include <string>
#include <string_view>

namespace rvr {

enum class CostMeasure {
  Default,
  RayTriangleTests,
  GridCells,
  TileTime,
  DepthTests,
  Shaded,
  Edges
};

std::string_view to_string(CostMeasure measure);        // "tests", "cells", ... ("default")
std::string_view describe(CostMeasure measure);         // "ray-triangle tests", ...
CostMeasure parse_cost_measure(std::string_view name);  // throws InputError listing the names
// The stats.h counter whose total a frame's cost sums to ("" for time, which is no counter;
// depth tests: samples_covered, as every fragment is tested).
std::string_view counter_of(CostMeasure measure);

// The measure a renderer counts: `asked`, or the first supported one for Default. Throws
// InputError naming the renderer and what it can count when `asked` is not supported.
CostMeasure resolve_cost_measure(std::string_view renderer, CostMeasure asked,
                                 std::initializer_list<CostMeasure> supported);

}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
#include "common/render/cost_measure.h"

#include <algorithm>
#include <array>

#include "common/render/stats.h"
#include "common/util/error.h"

namespace rvr {

namespace {

struct MeasureName {
  CostMeasure measure;
  std::string_view name, description, counter;
};
constexpr std::array<MeasureName, 7> kMeasures = {{
    {CostMeasure::Default, "default", "the renderer's first measure", ""},
    {CostMeasure::RayTriangleTests, "tests", "ray-triangle tests", counter::kRayTriangleTests},
    {CostMeasure::GridCells, "cells", "grid cells visited", counter::kGridCellsVisited},
    {CostMeasure::TileTime, "time", "render time in ns (per tile)", ""},
    {CostMeasure::DepthTests, "depth", "depth tests", counter::kSamplesCovered},
    {CostMeasure::Shaded, "shaded", "shaded samples", counter::kShadedSamples},
    {CostMeasure::Edges, "edges", "edge-function evaluations", counter::kEdgeFunctionEvaluations},
}};

const MeasureName& entry(CostMeasure measure) {
  return *std::find_if(kMeasures.begin(), kMeasures.end(),
                       [&](const MeasureName& m) { return m.measure == measure; });
}

std::string names(std::initializer_list<CostMeasure> measures) {
  std::string text;
  for (CostMeasure m : measures) text += (text.empty() ? "" : ", ") + std::string(to_string(m));
  return text;
}

}  // namespace

std::string_view to_string(CostMeasure measure) { return entry(measure).name; }
std::string_view describe(CostMeasure measure) { return entry(measure).description; }
std::string_view counter_of(CostMeasure measure) { return entry(measure).counter; }

CostMeasure parse_cost_measure(std::string_view name) {
  for (const MeasureName& m : kMeasures)
    if (m.name == name) return m.measure;
  throw_input_error("unknown cost measure '" + std::string(name) +
                    "'; choose one of: tests, cells, time, depth, shaded, edges");
}

CostMeasure resolve_cost_measure(std::string_view renderer, CostMeasure asked,
                                 std::initializer_list<CostMeasure> supported) {
  if (asked == CostMeasure::Default) return *supported.begin();
  if (std::find(supported.begin(), supported.end(), asked) != supported.end()) return asked;
  throw_input_error(std::string(renderer) + " cannot count " + std::string(describe(asked)) +
                    " per sample; it counts: " + names(supported));
}

}  // namespace rvr

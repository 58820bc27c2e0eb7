// SPDX-License-Identifier: Apache-2.0
#include "app/commands/log_lines.h"

#include <algorithm>
#include <ostream>
#include <string>

#include "app/commands/number_text.h"

namespace rvr {

void print_load_warnings(const Scene& scene, std::ostream& err) {
  for (const std::string& w : scene.warnings) err << "rvr: warning: " << w << "\n";
}

bool covers_any_sample(const Frame& frame) {
  return std::any_of(frame.triangle.begin(), frame.triangle.end(),
                     [](uint32_t id) { return id != kNoTriangle; });
}

void warn_if_nothing_covered(const Frame& frame, uint64_t triangles, std::string_view scene,
                             const LoadOptions& load, std::ostream& err) {
  if (triangles == 0 || covers_any_sample(frame)) return;
  LoadWarnings warnings(load);
  warnings.add(scene, 0,
               "no sample of the image sees a triangle: all " + std::to_string(triangles) +
                   (triangles == 1 ? " triangle is" : " triangles are") +
                   " edge-on, degenerate, culled or outside the view, and every pixel is the "
                   "background");
  for (const std::string& w : warnings.messages()) err << "rvr: warning: " << w << "\n";
}

void print_summary(std::ostream& log, std::string_view renderer, const RenderResult& r) {
  log << renderer << ":";
  for (Phase p : {Phase::Build, Phase::Render, Phase::Shade})
    if (r.median_seconds[int(p)] > 0.0)
      log << " " << to_string(p) << " " << milliseconds(r.median_seconds[int(p)]);
  log << ", memory peak " << megabytes(r.stats.memory.peak_total()) << "\n";
}

}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
#include "app/commands/log_lines.h"

#include <ostream>
#include <string>

#include "app/commands/number_text.h"

namespace rvr {

void print_load_warnings(const Scene& scene, std::ostream& err) {
  for (const std::string& w : scene.warnings) err << "rvr: warning: " << w << "\n";
}

void print_summary(std::ostream& log, std::string_view renderer, const RenderResult& r) {
  log << renderer << ":";
  for (Phase p : {Phase::Build, Phase::Render, Phase::Shade})
    if (r.median_seconds[int(p)] > 0.0)
      log << " " << to_string(p) << " " << milliseconds(r.median_seconds[int(p)]);
  log << ", memory peak " << megabytes(r.stats.memory.peak_total()) << "\n";
}

}  // namespace rvr

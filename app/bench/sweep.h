// SPDX-License-Identifier: Apache-2.0
#pragma once
// The performance sweep (`rvr bench`): its configurations, read from one file a reader can
// edit (bench/sweep.json, whose "about" says what each field means). A configuration is one
// renderer on one generated scene at one size and sample count; each is measured in a child
// process of its own (app/bench/measure.h), so that its peak resident set is its own.
#include <cstdint>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/bench/bench_config.h"
#include "common/render/registry.h"

namespace rvr {

// Renderers in the sweep file that are not registered (yet): left out, named in a note.
// The group of the peers bench/report/peers.sh measures (viewer_stream, llvmpipe_app, ...).
inline constexpr std::string_view kPeersGroup = "peers_external";

struct Sweep {
  std::vector<BenchConfig> configs;  // in the file's order: group by group
  std::vector<std::string> notes;    // what was left out, and why
  // The file's bisections, each with the defaults' processes, frames and warmup where it has
  // none of its own.
  nlohmann::json crossovers = nlohmann::json::array();
  // The peers outside the registry (bench/report/peers.sh): {"threads": T, "rounds": R}, or
  // null when the file has none, for --quick, and when --only does not match peers_external.
  nlohmann::json peers;
};

// Reads the sweep file; `quick` applies each group's "quick" overrides (and drops groups
// without one, the crossovers and the peers); `only` keeps the configurations whose name() contains
// a match of this ECMAScript regular expression (all when empty). Throws InputError naming the file
// and the field for a malformed sweep.
Sweep load_sweep(const std::string& path, bool quick, const std::string& only,
                 const RendererRegistry& registry);

// A generated scene's triangle count without generating it; 0 for a file (not read here).
uint64_t scene_triangle_count(const std::string& scene);

}  // namespace rvr

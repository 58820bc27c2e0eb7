// SPDX-License-Identifier: Apache-2.0
#pragma once
// The report of `rvr compare`, from one set of results: report.md for people (times, memory
// per ledger category, counters, the agreement of each renderer with the first and its
// verdict) and report.json for tools (the same, with every counter, comparison metric,
// threshold and the figures each verdict judged).
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "app/commands/render_repeated.h"
#include "common/compare/compare.h"
#include "common/compare/verdict.h"
#include "common/render/renderer.h"
#include "common/util/output_file.h"

namespace rvr {

struct CompareReport {
  std::string scene;
  size_t triangles = 0;
  RenderSettings settings;  // as rendered: the scene's shading unless --shading was given
  double load_seconds = 0.0;
  std::span<const std::string> renderers;  // the first is the reference
  std::span<const RenderResult> results;   // one per renderer
  // renderers[0] against renderers[i] for each i >= 1; their masks are in
  // mismatch_image_name(renderers[0], renderers[i]).
  std::span<const FrameComparison> comparisons;
  std::span<const Verdict> verdicts;  // one per comparison
};

// "raycast:embree" -> "raycast_embree", for the files a renderer's images go to.
std::string file_name_for(std::string_view renderer);
// "raycast_embree_vs_raster_tiled_mismatch.png"
std::string mismatch_image_name(std::string_view reference, std::string_view other);

std::string report_markdown(const CompareReport& report);
nlohmann::json report_json(const CompareReport& report);
// dir/report.md and dir/report.json, as two outputs of the batch (renamed with the images);
// throws InputError naming the file that cannot be written.
void write_report(const CompareReport& report, const std::filesystem::path& dir,
                  OutputBatch& outputs);

}  // namespace rvr

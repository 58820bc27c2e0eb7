// SPDX-License-Identifier: Apache-2.0
#include "app/commands/compare_report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "app/cli/json_document.h"
#include "app/commands/number_text.h"
#include "app/commands/render_json.h"
#include "common/shading/shading.h"
#include "common/util/error.h"

namespace rvr {

namespace {

// "| category | a | b |\n|---|---|---|\n"
void table_header(std::ostream& md, std::string_view first, std::span<const std::string> names) {
  md << "| " << first << " |";
  for (const std::string& n : names) md << " " << n << " |";
  md << "\n|---|";
  for (size_t i = 0; i < names.size(); ++i) md << "---|";
  md << "\n";
}

}  // namespace

std::string file_name_for(std::string_view renderer) {
  std::string s(renderer);
  std::replace(s.begin(), s.end(), ':', '_');
  return s;
}

std::string mismatch_image_name(std::string_view reference, std::string_view other) {
  return file_name_for(reference) + "_vs_" + file_name_for(other) + "_mismatch.png";
}

std::string report_markdown(const CompareReport& r) {
  const std::span<const std::string> names = r.renderers;
  const RenderSettings& settings = r.settings;
  std::ostringstream md;
  // Step 1: the run, and one row of times and memory per renderer.
  md << "# rvr compare: " << r.scene << "\n\n"
     << r.triangles << " triangles, " << settings.width << "x" << settings.height << ", "
     << settings.spp << " spp, " << to_string(settings.shading) << " shading, threads "
     << (settings.threads == 0 ? std::string("all") : std::to_string(settings.threads)) << ".\n\n";
  if (!r.verdicts.empty()) {
    const size_t worst = worst_verdict(r.verdicts);
    md << "**Verdict: " << to_string(r.verdicts[worst].level) << "** (" << names[0] << " vs "
       << names[worst + 1] << "): " << r.verdicts[worst].reason << ".\n\n";
  }
  md << "| renderer | build | render | shade | memory peak | image |\n|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < names.size(); ++i) {
    const RenderResult& result = r.results[i];
    md << "| " << names[i] << " | " << milliseconds(result.median_seconds[int(Phase::Build)])
       << " | " << milliseconds(result.median_seconds[int(Phase::Render)]) << " | "
       << (result.median_seconds[int(Phase::Shade)] > 0.0
               ? milliseconds(result.median_seconds[int(Phase::Shade)])
               : std::string("(in render)"))
       << " | " << megabytes(result.stats.memory.peak_total()) << " | " << file_name_for(names[i])
       << ".png |\n";
  }

  // Step 2: memory per ledger category, and every counter any renderer reported.
  md << "\nMemory (peak bytes per category of the ledger):\n\n";
  table_header(md, "category", names);
  for (int category = 0; category < kMemoryCategoryCount; ++category) {
    md << "| " << to_string(MemoryCategory(category)) << " |";
    for (const RenderResult& result : r.results)
      md << " " << megabytes(result.stats.memory.peak(MemoryCategory(category))) << " |";
    md << "\n";
  }
  md << "\nCounters:\n\n";
  table_header(md, "counter", names);
  std::vector<std::string> counter_names;
  for (const RenderResult& result : r.results)
    for (const auto& [k, v] : result.stats.counters)
      if (std::find(counter_names.begin(), counter_names.end(), k) == counter_names.end())
        counter_names.push_back(k);
  for (const std::string& k : counter_names) {
    md << "| " << k << " |";
    for (const RenderResult& result : r.results) md << " " << result.stats.count(k) << " |";
    md << "\n";
  }

  // Step 3: how each renderer agrees with the first, and the verdicts.
  if (names.size() >= 2) {
    md << "\n## Agreement\n\n";
    for (size_t i = 1; i < names.size(); ++i) {
      const FrameComparison& cmp = r.comparisons[i - 1];
      const double fraction =
          cmp.covered ? 100.0 * double(cmp.id_mismatches) / double(cmp.covered) : 0.0;
      md << "**" << names[0] << " vs " << names[i] << "**: " << cmp.id_mismatches << " of "
         << cmp.covered << " covered samples see a different triangle (" << std::setprecision(3)
         << fraction << "%); " << cmp.id_mismatches_off_edge
         << " of them lie farther than 1/128 pixel from an edge, of which " << cmp.depth_ties
         << " are depth ties (surfaces at one depth) and " << cmp.unexplained
         << " are unexplained. Where both see the same triangle (" << cmp.depth_compared
         << " samples), depths differ by at most " << number_text(cmp.max_depth_difference)
         << " of themselves. " << cmp.pixels_differing
         << " pixels differ in 8-bit colour, by at most " << cmp.max_channel_difference
         << " steps; PSNR "
         << (std::isfinite(cmp.psnr_db) ? std::to_string(cmp.psnr_db) + " dB"
                                        : std::string("infinite (identical)"))
         << ". Mismatching pixels: " << mismatch_image_name(names[0], names[i]) << "\n\n"
         << "Verdict: **" << r.verdicts[i - 1].line() << "**.\n\n";
    }
    md << "A sample that lies on an edge shared by two triangles (or on a silhouette) within "
          "rounding distance may go to either side: ray casting and rasterization round "
          "differently there. Those are ties, not bugs. Mismatches far from any edge would be a "
          "bug in one of the loops.\n\n"
       << "The mismatch pictures show the reference image (" << names[0] << ") dimmed to "
       << mismatch_colour_name(PixelAgreement::Agree) << ", and each pixel where a sample sees "
       << "another triangle in the colour of its worst sample:\n\n"
       << "- " << mismatch_colour_name(PixelAgreement::EdgeTie)
       << ": edge tie, within 1/128 pixel of an edge of either triangle\n"
       << "- " << mismatch_colour_name(PixelAgreement::DepthTie)
       << ": depth tie, both triangles at one depth or crossing within 1/128 pixel, or one on "
          "the near or far plane\n"
       << "- " << mismatch_colour_name(PixelAgreement::Unexplained)
       << ": unexplained, a bug in one of the loops\n\n";
    const Thresholds& t = r.verdicts.front().thresholds;
    md << "Thresholds: at most "
       << (t.max_mismatch_percent ? number_text(*t.max_mismatch_percent) + "%"
                                  : std::string("the share within reach of an edge"))
       << " of covered samples may see another triangle, coplanar and crossing ties aside "
          "(--max-mismatch-percent), at most "
       << t.max_unexplained << " of them unexplained (--max-unexplained); depths may differ by "
       << number_text(t.depth_tolerance)
       << " of themselves (--depth-tolerance). Colour, on the pixels "
       << "where visibility agrees, as OpenImageIO's idiff judges it: --fail "
       << number_text(t.fail) << " --failpercent " << number_text(t.fail_percent) << " --hardfail "
       << number_text(t.hard_fail) << " --allowfailures " << t.allow_failures << " --warn "
       << number_text(t.warn) << " --warnpercent " << number_text(t.warn_percent)
       << " (differences of 8-bit sRGB values, scaled to [0, 1]).\n";
  } else {
    md << "\nOnly one renderer exists in this build, so there is nothing to compare yet.\n";
  }
  return md.str();
}

nlohmann::json report_json(const CompareReport& r) {
  nlohmann::json j = {{"scene", r.scene},
                      {"triangles", r.triangles},
                      {"settings", settings_json(r.settings)},
                      {"load_seconds", r.load_seconds}};
  for (size_t i = 0; i < r.renderers.size(); ++i) {
    nlohmann::json stats = r.results[i].stats.to_json();
    stats["seconds"] = phases_json(r.results[i].median_seconds);
    j["renderers"][r.renderers[i]] = stats;
  }
  for (size_t i = 1; i < r.renderers.size(); ++i) {
    nlohmann::json& cmp = j["comparisons"][r.renderers[0] + " vs " + r.renderers[i]];
    cmp = r.comparisons[i - 1].to_json();
    cmp["verdict"] = r.verdicts[i - 1].to_json();
  }
  if (!r.verdicts.empty()) {
    const size_t worst = worst_verdict(r.verdicts);
    j["verdict"] = r.verdicts[worst].to_json();
    j["verdict"]["comparison"] = r.renderers[0] + " vs " + r.renderers[worst + 1];
  }
  add_document_header(j, kCompareReportSchemaVersion);
  return j;
}

void write_report(const CompareReport& report, const std::filesystem::path& dir,
                  OutputBatch& outputs) {
  outputs.add((dir / "report.md").string()).write(report_markdown(report));
  outputs.add((dir / "report.json").string()).write(report_json(report).dump(2) + "\n");
}

}  // namespace rvr

// rvr compare: one scene through several renderers, their images, the pictures of where and
// why each disagrees with the first, a verdict on each (common/verdict.h), and the report
// (app/report.h).
#include "common/compare.h"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <ostream>

#include "app/commands.h"
#include "app/renderers.h"
#include "app/report.h"
#include "app/shared.h"
#include "common/error.h"
#include "common/image_io.h"
#include "common/output_file.h"
#include "common/scene_loader.h"
#include "common/verdict.h"

namespace rvr {

namespace {

std::vector<std::string> default_pair(const RendererRegistry& registry, std::ostream& log) {
  // The fastest variant of each loop order that this build has.
  const std::vector<std::vector<std::string>> families = {
      {"raycast:embree", "raycast:grid", "raycast:brute"},
      {"raster:tiled", "raster:scanline", "raster:bbox", "raster:full"}};
  std::vector<std::string> chosen;
  for (const auto& family : families) {
    auto it = std::find_if(family.begin(), family.end(),
                           [&](const std::string& n) { return registry.contains(n); });
    if (it != family.end())
      chosen.push_back(*it);
    else
      log << "note: no " << family.front().substr(0, family.front().find(':'))
          << " renderer exists yet; rendering with what exists\n";
  }
  if (chosen.empty()) throw_input_error("no renderer is registered in this build");
  return chosen;
}

}  // namespace

int run_compare(const CompareCommand& c, std::ostream& log) {
  check_render_settings(c.settings);
  const RendererRegistry registry = all_renderers();
  const std::vector<std::string> names =
      c.renderers.empty() ? default_pair(registry, log) : c.renderers;
  std::vector<std::unique_ptr<Renderer>> renderers;
  for (const std::string& n : names)
    renderers.push_back(registry.create(n));  // unknown names fail early

  const int64_t load_start = monotonic_ns();
  std::vector<const Renderer*> used;
  for (const auto& r : renderers) used.push_back(r.get());
  const Scene scene = load_scene_within_budget(c.scene, used, c.settings);
  const double load = double(monotonic_ns() - load_start) * 1e-9;
  RenderSettings settings = c.settings;
  if (!c.shading_given) settings.shading = scene.shading;
  const Camera camera = make_camera(scene, settings);

  // The folder before the work (it exists or can be made, and is writable). Each output is
  // written as a temporary, and all are renamed only after the report: a failure on the way
  // leaves none of them.
  const std::filesystem::path dir(c.out_dir);
  check_output_path((dir / "report.md").string());
  OutputBatch outputs;

  // Step 1: each renderer's image and triangle ids.
  std::vector<RenderResult> results;
  for (size_t i = 0; i < renderers.size(); ++i) {
    results.push_back(render_repeated(*renderers[i], scene, settings, 1, load));
    const RenderResult& r = results.back();
    print_summary(log, names[i], r);
    const std::string base = file_name_for(names[i]);
    write_frame_color(outputs.add((dir / (base + ".png")).string()), r.frame);
    write_image(outputs.add((dir / (base + "_id.png")).string()), id_image(r.frame));
  }

  // Step 2: each against the first: where and why they disagree, and the verdict.
  std::vector<FrameComparison> comparisons;
  std::vector<Verdict> verdicts;
  for (size_t i = 1; i < results.size(); ++i) {
    const FrameComparison& cmp =
        comparisons.emplace_back(compare_frames(results[0].frame, results[i].frame, scene, camera));
    verdicts.push_back(judge(cmp, c.thresholds));
    write_image(outputs.add((dir / mismatch_image_name(names[0], names[i])).string()),
                mismatch_image(results[0].frame, cmp));
    log << names[0] << " vs " << names[i] << ": " << cmp.id_mismatches << " id mismatches of "
        << cmp.covered << " covered samples (" << cmp.id_mismatches_off_edge << " off-edge, "
        << cmp.unexplained << " unexplained), " << cmp.pixels_differing << " pixels differ\n";
  }

  // Step 3: the report, then the one verdict line: the worst comparison's.
  const CompareReport report{
      c.scene, scene.mesh.triangle_count(), settings, load, names, results, comparisons, verdicts};
  write_report(report, dir, outputs);
  outputs.commit();
  log << "wrote " << (dir / "report.md").string() << " and images in " << c.out_dir << "/\n";
  if (verdicts.empty()) {
    log << "PASS: one renderer only, nothing to compare\n";
    return 0;
  }
  const size_t worst = worst_verdict(verdicts);
  const Verdict& verdict = verdicts[worst];
  if (verdicts.size() == 1)
    log << verdict.line() << "\n";
  else
    log << to_string(verdict.level) << ": " << names[0] << " vs " << names[worst + 1] << ": "
        << verdict.reason << "\n";
  return verdict.level == VerdictLevel::Fail ? kExitComparisonFailed : 0;
}

}  // namespace rvr

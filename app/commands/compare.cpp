// SPDX-License-Identifier: Apache-2.0
// rvr compare: one scene through several renderers, their images, the pictures of where and
// why each disagrees with the first, a verdict on each (common/compare/verdict.h), and the report
// (app/commands/compare_report.h). With --image, the second "renderer" is an image made elsewhere
// (with its ids and depths when given), checked against one reference in the same way.
#include "common/compare/compare.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>
#include <ostream>

#include "app/cli/exit_codes.h"
#include "app/cli/renderers.h"
#include "app/commands/compare_command.h"
#include "app/commands/compare_report.h"
#include "app/commands/log_lines.h"
#include "app/commands/render_repeated.h"
#include "app/commands/scene_within_budget.h"
#include "common/compare/verdict.h"
#include "common/frame/frame_files.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "common/util/output_file.h"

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

// An image rendered elsewhere, read and checked before anything is rendered.
struct ExternalImages {
  Image color;
  std::vector<uint32_t> ids;  // per sample, empty when not given
  std::vector<float> depth;   // per sample, empty when not given
};

ExternalImages read_external_images(const CompareCommand& c) {
  const RenderSettings& s = c.settings;
  ExternalImages images{read_image(c.image), {}, {}};
  if (images.color.width != s.width || images.color.height != s.height)
    throw_input_error(c.image, 0,
                      "image is " + std::to_string(images.color.width) + "x" +
                          std::to_string(images.color.height) + ", the comparison renders " +
                          std::to_string(s.width) + "x" + std::to_string(s.height) + " (--size)");
  if (!c.id_image.empty()) images.ids = read_id_exr(c.id_image, s.width, s.height, s.spp);
  if (!c.depth_image.empty())
    images.depth = read_depth_exr(c.depth_image, s.width, s.height, s.spp);
  return images;
}

// The external images as a frame beside the reference's. What was not given is taken from
// the reference, so it agrees by construction: without ids every pixel is judged on colour,
// without depths no depth is judged.
RenderResult external_result(const ExternalImages& images, const Frame& reference,
                             const Scene& scene, const std::string& id_path) {
  RenderResult result;
  Frame& f = result.frame;
  f = Frame::allocate(reference.width, reference.height, reference.spp, glm::vec3(0.0f), false,
                      nullptr);
  // The pixel's colour times spp in sample 0 and nothing in the others: the box filter's mean
  // gives it back exactly (spp is a power of two), where spp copies would round.
  for (size_t p = 0; p < images.color.pixels.size(); ++p)
    f.color[p * f.spp] = images.color.pixels[p] * float(f.spp);
  if (images.ids.empty()) {
    std::copy(reference.triangle.begin(), reference.triangle.end(), f.triangle.begin());
  } else {
    for (size_t i = 0; i < images.ids.size(); ++i)
      if (images.ids[i] != kNoTriangle && images.ids[i] >= scene.mesh.triangle_count())
        throw_input_error(
            id_path, 0,
            "pixel (" + std::to_string(i / f.spp % f.width) + ", " +
                std::to_string(i / f.spp / f.width) + ") sample " + std::to_string(i % f.spp) +
                " holds triangle id " + std::to_string(images.ids[i]) + ", but the scene has " +
                std::to_string(scene.mesh.triangle_count()) + " triangles (4294967295 is none)");
    std::copy(images.ids.begin(), images.ids.end(), f.triangle.begin());
  }
  if (images.depth.empty())
    std::copy(reference.depth.begin(), reference.depth.end(), f.depth.begin());
  else
    std::copy(images.depth.begin(), images.depth.end(), f.depth.begin());
  return result;
}

// The one reference renderer for --image: --renderers' one name, else kDefaultReference.
std::string reference_for_image(const CompareCommand& c, const RendererRegistry& registry,
                                std::ostream& log) {
  if (c.renderers.size() > 1)
    throw UsageError("--image is checked against one reference renderer; --renderers names " +
                     std::to_string(c.renderers.size()));
  if (!c.renderers.empty()) return c.renderers.front();
  return registry.contains(kDefaultReference) ? kDefaultReference
                                              : default_pair(registry, log).front();
}

// judge()'s verdict, except that a comparison of two frames in which no sample sees a
// triangle compared nothing: it fails unless allowed.
Verdict judge_covered(const FrameComparison& comparison, const CompareCommand& c) {
  Verdict v = judge(comparison, c.thresholds);
  if (comparison.covered != 0) return v;
  if (c.allow_empty) {
    v.reason = "no sample of either image sees a triangle (allowed by --allow-empty); " + v.reason;
  } else {
    v.level = VerdictLevel::Fail;
    v.reason =
        "no sample of either image sees a triangle, so nothing was compared (--allow-empty "
        "passes such a comparison)";
  }
  return v;
}

}  // namespace

int run_compare(const CompareCommand& c, std::ostream& log) {
  check_render_settings(c.settings);
  const RendererRegistry registry = all_renderers();
  const bool external = !c.image.empty();
  std::vector<std::string> names = external ? std::vector{reference_for_image(c, registry, log)}
                                   : c.renderers.empty() ? default_pair(registry, log)
                                                         : c.renderers;
  // One renderer compares nothing: a stray comma in a CI script ("--renderers A,") must not
  // pass.
  if (names.size() < 2 && !external)
    throw UsageError("--renderers " + (names.empty() ? std::string() : names[0]) +
                     ": a comparison needs two renderers or more (A,B), or one and --image");
  std::vector<std::unique_ptr<Renderer>> renderers;
  for (const std::string& n : names)
    renderers.push_back(registry.create(n));  // unknown names fail early
  const ExternalImages images = external ? read_external_images(c) : ExternalImages{};

  // On a terminal: the scene's loading, then each renderer's tiles or triangles done.
  RenderProgressDisplay progress(std::cerr, show_progress(c.progress));
  const ProgressTicker ticker(progress);
  progress.begin_stage(kLoadingStage, 0);
  const int64_t load_start = monotonic_ns();
  std::vector<const Renderer*> used;
  for (const auto& r : renderers) used.push_back(r.get());
  const Scene scene = load_scene_within_budget(c.scene, used, c.settings, c.load);
  progress.end_stage();
  print_load_warnings(scene, std::cerr);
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
  settings.progress = progress.counter();
  std::vector<RenderResult> results;
  for (size_t i = 0; i < renderers.size(); ++i) {
    progress.begin_stage(names.size() > 1 ? names[i] + " " + std::to_string(i + 1) + "/" +
                                                std::to_string(names.size())
                                          : names[i],
                         1);
    results.push_back(render_repeated(*renderers[i], scene, settings, 1, 0, load, &progress));
    progress.end_stage();
    const RenderResult& r = results.back();
    print_summary(log, names[i], r);
    const std::string base = file_name_for(names[i]);
    write_frame_color(outputs.add((dir / (base + ".png")).string()), r.frame);
    write_image(outputs.add((dir / (base + "_id.png")).string()), id_image(r.frame));
  }

  if (external) {
    names.emplace_back("image");
    results.push_back(external_result(images, results[0].frame, scene, c.id_image));
    write_image(outputs.add((dir / "image.png").string()), images.color);
    log << "image: " << c.image << (c.id_image.empty() ? "" : ", ids " + c.id_image)
        << (c.depth_image.empty() ? "" : ", depths " + c.depth_image) << "\n";
    if (c.id_image.empty())
      log << "note: no --id-image: visibility is not checked, and every pixel is judged on "
             "colour (edge ties included)\n";
  }

  // Step 2: each against the first: where and why they disagree, and the verdict.
  std::vector<FrameComparison> comparisons;
  std::vector<Verdict> verdicts;
  for (size_t i = 1; i < results.size(); ++i) {
    const FrameComparison& cmp =
        comparisons.emplace_back(compare_frames(results[0].frame, results[i].frame, scene, camera));
    verdicts.push_back(judge_covered(cmp, c));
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
  const size_t worst = worst_verdict(verdicts);
  const Verdict& verdict = verdicts[worst];
  if (verdicts.size() == 1)
    log << verdict.line() << "\n";
  else
    log << to_string(verdict.level) << ": " << names[0] << " vs " << names[worst + 1] << ": "
        << verdict.reason << "\n";
  return verdict.level == VerdictLevel::Fail ? kExitComparisonFailed : kExitSuccess;
}

}  // namespace rvr

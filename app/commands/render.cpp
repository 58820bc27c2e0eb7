// SPDX-License-Identifier: Apache-2.0
// rvr render: one renderer, one scene (in memory or streamed), images and Stats written.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/arguments.h"
#include "app/cli/exit_codes.h"
#include "app/cli/json_document.h"
#include "app/cli/renderers.h"
#include "app/commands/log_lines.h"
#include "app/commands/render_command.h"
#include "app/commands/render_json.h"
#include "app/commands/render_repeated.h"
#include "app/commands/scene_within_budget.h"
#include "common/frame/frame_files.h"
#include "common/render/memory_budget.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "common/util/output_file.h"
#include "common/util/process_memory.h"

namespace rvr {

int run_render(const RenderCommand& c, std::ostream& log) {
  check_repeat(c.repeat);
  check_warmup(c.warmup);
  check_render_settings(c.settings);
  // The outputs before the work: a path that cannot be written is refused now, not after it.
  std::vector<std::string> outputs_named;
  for (const std::string* path : {&c.out, &c.depth_out, &c.id_out, &c.stats_out})
    if (!path->empty()) outputs_named.push_back(*path);
  check_output_paths(outputs_named);
  for (const std::string* path : {&c.out, &c.depth_out, &c.id_out})
    if (!path->empty()) check_image_format(*path);
  const RendererRegistry registry = all_renderers();
  const std::unique_ptr<Renderer> renderer = registry.create(c.renderer);
  RenderSettings settings = c.settings;

  const double startup_seconds = seconds_since_process_start();
  // What the process holds before the scene (libraries, runtime): the benchmarks' baseline.
  const int64_t baseline_rss = process_peak_rss_bytes();
  const double cpu_start = process_cpu_seconds();
  RenderResult result;
  Scene scene;
  // On a terminal: the frames and their tiles or triangles done, once past a second.
  RenderProgressDisplay progress(std::cerr, show_progress(c.progress));
  const ProgressTicker ticker(progress);
  settings.progress = progress.counter();
  progress.begin_stage(kLoadingStage, 0);
  const int64_t load_start = monotonic_ns();
  if (c.stream) {
    if (!renderer->can_stream()) throw_input_error(cannot_stream_message(c.renderer));
    // A generator's size is known from its name, before its bounds are computed; an OBJ's
    // once its positions are read.
    if (const std::optional<SceneSize> size = scene_size_from_name(c.scene))
      check_memory_budget(*renderer, streamed_scene(size->triangles), settings);
    StreamedScene streamed = open_scene_stream(c.scene, within_reading_limit(c.load, settings));
    progress.end_stage();
    print_load_warnings(streamed.environment, std::cerr);
    check_memory_budget(
        *renderer,
        streamed_scene(streamed.triangles->size_hint(), streamed.triangles->resident_bytes()),
        settings);
    const double load = double(monotonic_ns() - load_start) * 1e-9;
    if (!c.shading_given) settings.shading = streamed.environment.shading;
    // What the stream keeps while it runs (an OBJ's positions); a generator keeps nothing.
    progress.begin_stage("", c.warmup + c.repeat);
    result = render_repeated(
        c.repeat, c.warmup, load, int64_t(streamed.triangles->resident_bytes()),
        [&](Stats& stats, Frame& frame) {
          frame =
              renderer->render_stream(streamed.environment, *streamed.triangles, settings, stats);
        },
        &progress);
    scene = std::move(streamed.environment);
  } else {
    scene = load_scene_within_budget(c.scene, {renderer.get()}, settings, c.load);
    progress.end_stage();
    print_load_warnings(scene, std::cerr);
    const double load = double(monotonic_ns() - load_start) * 1e-9;
    if (!c.shading_given) settings.shading = scene.shading;
    progress.begin_stage("", c.warmup + c.repeat);
    result = render_repeated(*renderer, scene, settings, c.repeat, c.warmup, load, &progress);
  }
  progress.end_stage();
  warn_if_nothing_covered(
      result.frame,
      c.stream ? result.stats.count(counter::kTrianglesIn) : scene.mesh.triangle_count(), c.scene,
      c.load, std::cerr);

  // Before the images are written: what loading and rendering held at most, and their CPU.
  const int64_t render_peak_rss = process_peak_rss_bytes();
  const double cpu_per_frame = (process_cpu_seconds() - cpu_start) / (c.warmup + c.repeat);

  // Every output as a temporary, then all renamed: an error on any leaves none of them.
  const int64_t write_start = monotonic_ns();
  OutputBatch outputs;
  write_frame_color(outputs.add(c.out), result.frame);
  // A buffer as its raw per-sample EXR (the encodings rvr compare --image reads), or as a
  // picture in any other format.
  auto write_buffer = [&](const std::string& path, auto write_raw, Image (*picture)(const Frame&)) {
    if (path.empty()) return;
    OutputFile& file = outputs.add(path);
    if (path.ends_with(".exr"))
      write_raw(file, result.frame);
    else
      write_image(file, picture(result.frame));
  };
  write_buffer(
      c.depth_out, [](OutputFile& f, const Frame& frame) { write_depth_exr(f, frame); },
      depth_image);
  write_buffer(
      c.id_out, [](OutputFile& f, const Frame& frame) { write_id_exr(f, frame); }, id_image);
  result.median_seconds[int(Phase::Write)] = double(monotonic_ns() - write_start) * 1e-9;

  if (!c.stats_out.empty()) {
    nlohmann::json j = result.stats.to_json();
    j["seconds"] = phases_json(result.median_seconds);
    j["seconds_are"] = c.repeat > 1 ? "median of repeats" : "single run";
    j["repeat"] = c.repeat;
    j["warmup"] = c.warmup;  // frames rendered first, in no figure here
    // Each timed frame's phases, in order: the samples behind the medians.
    nlohmann::json per_frame = nlohmann::json::object();
    for (int p = 0; p < kPhaseCount; ++p) {
      nlohmann::json& list = per_frame[std::string(to_string(Phase(p)))] = nlohmann::json::array();
      for (const auto& frame : result.frame_seconds) list.push_back(frame[p]);
    }
    j["frame_seconds"] = per_frame;
    // The timed frames together, for how many CPUs they kept busy: CPU over wall.
    j["timed_wall_seconds"] = result.timed_wall_seconds;
    j["timed_cpu_seconds"] = result.timed_cpu_seconds;
    j["warmup_wall_seconds"] = result.warmup_wall_seconds;
    j["renderer"] = c.renderer;
    j["scene"] = c.scene;
    j["triangles"] = c.stream ? nlohmann::json(result.stats.count(counter::kTrianglesIn))
                              : nlohmann::json(scene.mesh.triangle_count());
    j["streamed"] = c.stream;
    j["settings"] = settings_json(settings);
    // the whole process's peak, beside the ledger's categories: libraries and allocator included
    j["process_peak_rss_bytes"] = process_peak_rss_bytes();
    // the same before loading the scene and after rendering (before writing the images)
    j["process_baseline_rss_bytes"] = baseline_rss;
    j["render_peak_rss_bytes"] = render_peak_rss;
    j["render_cpu_seconds_per_frame"] = cpu_per_frame;  // loading and warm-up included, writing not
    // from exec to here: the loader and the libraries' constructors, before any phase
    j["process_startup_seconds"] = startup_seconds;
    add_document_header(j, kRenderStatsSchemaVersion);
    outputs.add(c.stats_out).write(j.dump(2) + "\n");
  }
  outputs.commit();

  print_summary(log, c.renderer, result);
  log << "wrote " << c.out << "\n";
  if (!c.stats_out.empty()) log << "wrote " << c.stats_out << "\n";
  return kExitSuccess;
}

}  // namespace rvr

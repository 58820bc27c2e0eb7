// rvr render: one renderer, one scene (in memory or streamed), images and Stats written.
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/renderers.h"
#include "app/shared.h"
#include "common/error.h"
#include "common/image_io.h"
#include "common/memory_budget.h"
#include "common/output_file.h"
#include "common/process_memory.h"
#include "common/scene_loader.h"

namespace rvr {

int run_render(const RenderCommand& c, std::ostream& log) {
  if (c.repeat < 1 || c.repeat > 1000)
    throw_input_error("--repeat must be 1 to 1000, got " + std::to_string(c.repeat));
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

  RenderResult result;
  Scene scene;
  const int64_t load_start = monotonic_ns();
  if (c.stream) {
    if (!renderer->can_stream()) throw_input_error(cannot_stream_message(c.renderer));
    // A generator's size is known from its name, before its bounds are computed; an OBJ's
    // once its positions are read.
    if (const std::optional<SceneSize> size = scene_size_from_name(c.scene))
      check_memory_budget(*renderer, *size, settings, true);
    StreamedScene streamed = open_scene_stream(c.scene);
    check_memory_budget(*renderer, {streamed.triangles->size_hint(), 0}, settings, true);
    const double load = double(monotonic_ns() - load_start) * 1e-9;
    if (!c.shading_given) settings.shading = streamed.environment.shading;
    // What the stream keeps while it runs (an OBJ's positions); a generator keeps nothing.
    result = render_repeated(c.repeat, load, int64_t(streamed.triangles->resident_bytes()),
                             [&](Stats& stats, Frame& frame) {
                               frame = renderer->render_stream(
                                   streamed.environment, *streamed.triangles, settings, stats);
                             });
    scene = std::move(streamed.environment);
  } else {
    scene = load_scene_within_budget(c.scene, {renderer.get()}, settings);
    const double load = double(monotonic_ns() - load_start) * 1e-9;
    if (!c.shading_given) settings.shading = scene.shading;
    result = render_repeated(*renderer, scene, settings, c.repeat, load);
  }

  // Every output as a temporary, then all renamed: an error on any leaves none of them.
  const int64_t write_start = monotonic_ns();
  OutputBatch outputs;
  write_frame_color(outputs.add(c.out), result.frame);
  if (!c.depth_out.empty()) {
    OutputFile& depth = outputs.add(c.depth_out);
    if (c.depth_out.ends_with(".exr"))
      write_depth_exr(depth, result.frame);
    else
      write_image(depth, depth_image(result.frame));
  }
  if (!c.id_out.empty()) write_image(outputs.add(c.id_out), id_image(result.frame));
  result.median_seconds[int(Phase::Write)] = double(monotonic_ns() - write_start) * 1e-9;

  if (!c.stats_out.empty()) {
    nlohmann::json j = result.stats.to_json();
    j["seconds"] = phases_json(result.median_seconds);
    j["seconds_are"] = c.repeat > 1 ? "median of repeats" : "single run";
    j["repeat"] = c.repeat;
    j["renderer"] = c.renderer;
    j["scene"] = c.scene;
    j["triangles"] = c.stream ? nlohmann::json(result.stats.count(counter::kTrianglesIn))
                              : nlohmann::json(scene.mesh.triangle_count());
    j["streamed"] = c.stream;
    j["settings"] = settings_json(settings);
    // the whole process's peak, beside the ledger's categories: libraries and allocator included
    j["process_peak_rss_bytes"] = process_peak_rss_bytes();
    outputs.add(c.stats_out).write(j.dump(2) + "\n");
  }
  outputs.commit();

  print_summary(log, c.renderer, result);
  log << "wrote " << c.out << "\n";
  if (!c.stats_out.empty()) log << "wrote " << c.stats_out << "\n";
  return 0;
}

}  // namespace rvr

#include "app/shared.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "common/render/memory_budget.h"
#include "common/scene/scene_loader.h"
#include "common/shading/shading.h"

namespace rvr {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string megabytes(int64_t bytes) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << double(bytes) / (1024.0 * 1024.0) << " MiB";
  return s.str();
}

std::string milliseconds(double seconds) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << seconds * 1e3 << " ms";
  return s.str();
}

std::string file_name_for(std::string_view renderer) {
  std::string s(renderer);
  std::replace(s.begin(), s.end(), ':', '_');
  return s;
}

nlohmann::json settings_json(const RenderSettings& s) {
  nlohmann::json options = nlohmann::json::object();
  for (const auto& [k, v] : s.options) options[k] = v;
  return {{"width", s.width},
          {"height", s.height},
          {"spp", s.spp},
          {"shading", std::string(to_string(s.shading))},
          {"threads", s.threads},
          {"shadows", s.shadows},
          {"cull_backfaces", s.cull_backfaces},
          {"deferred", s.deferred},
          {"options", options}};
}

nlohmann::json phases_json(const std::array<double, kPhaseCount>& seconds) {
  nlohmann::json phases = nlohmann::json::object();
  for (int p = 0; p < kPhaseCount; ++p) phases[std::string(to_string(Phase(p)))] = seconds[p];
  return phases;
}

Scene load_scene_within_budget(const std::string& source,
                               const std::vector<const Renderer*>& renderers,
                               const RenderSettings& settings, const LoadOptions& load) {
  auto check = [&](const SceneSize& size) {
    for (const Renderer* r : renderers) check_memory_budget(*r, size, settings);
  };
  if (const std::optional<SceneSize> size = scene_size_from_name(source)) check(*size);
  Scene scene = load_scene(source, load);
  check({scene.mesh.triangle_count(), scene.mesh.vertex_count()});
  return scene;
}

RenderResult render_repeated(const Renderer& renderer, const Scene& scene,
                             const RenderSettings& settings, int repeat, double load_seconds,
                             RenderProgressDisplay* progress) {
  return render_repeated(
      repeat, load_seconds, int64_t(scene.mesh.bytes()),
      [&](Stats& stats, Frame& frame) { renderer.render_into(scene, settings, stats, frame); },
      progress);
}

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

// SPDX-License-Identifier: Apache-2.0
#include "app/cli/arguments.h"

#include <charconv>
#include <iomanip>
#include <sstream>
#include <string_view>

#include "app/cli/renderers.h"
#include "common/frame/frame.h"
#include "common/shading/shading.h"
#include "common/util/error.h"
#include "common/util/options.h"

namespace rvr {

std::pair<int, int> parse_size(const std::string& text) {
  const size_t x = text.find('x');
  auto parse = [&](std::string_view s) {
    long long v = -1;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty())
      throw_input_error("--size: expected WIDTHxHEIGHT such as 800x600, got '" + text + "'");
    return v;
  };
  if (x == std::string::npos)
    throw_input_error("--size: expected WIDTHxHEIGHT such as 800x600, got '" + text + "'");
  const long long w = parse(std::string_view(text).substr(0, x));
  const long long h = parse(std::string_view(text).substr(x + 1));
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
    throw_input_error("--size " + text + ": each side must be 1 to " +
                      std::to_string(kMaxImageSide));
  return {int(w), int(h)};
}

void parse_option(const std::string& text, RenderSettings& settings) {
  add_option(settings.options, text, "--option");
}

LineAlgorithm parse_line_algorithm(const std::string& text) {
  if (text == "naive") return LineAlgorithm::Naive;
  if (text == "dda") return LineAlgorithm::Dda;
  if (text == "bresenham") return LineAlgorithm::Bresenham;
  throw_input_error("--wireframe: unknown line algorithm '" + text +
                    "'; known: naive, dda, bresenham");
}

ShadingMode parse_shading(const std::string& text) {
  const auto mode = parse_shading_mode(text);
  if (!mode)
    throw_input_error("--shading: unknown mode '" + text +
                      "'; known modes: " + shading_mode_names());
  return *mode;
}

void check_repeat(int repeat) {
  if (repeat < 1 || repeat > 1000)
    throw_input_error("--repeat must be 1 to 1000, got " + std::to_string(repeat));
}

void check_warmup(int warmup) {
  if (warmup < 0 || warmup > 1000)
    throw_input_error("--warmup must be 0 to 1000, got " + std::to_string(warmup));
}

void check_render_command_line(const std::string& renderer, const RenderSettings& settings,
                               bool stream) {
  as_usage_error([&] {
    check_render_settings(settings);
    const std::unique_ptr<Renderer> chosen = all_renderers().create(renderer);
    (void)chosen->options().parse(settings.options, renderer);
    const bool ray_caster = renderer.starts_with("raycast:");
    const bool rasterizer = renderer.starts_with("raster:");
    if (ray_caster && settings.deferred)
      throw_input_error("--deferred is a raster option: " + renderer +
                        " shades each sample once already");
    if (ray_caster && settings.wireframe != LineAlgorithm::None)
      throw_input_error("--wireframe is a raster option: " + renderer + " does not draw lines");
    if (rasterizer && settings.shadows)
      throw_input_error("--shadows needs a ray caster (a shadow ray per sample and light): " +
                        renderer + " only sees what the camera sees");
    if (stream && !chosen->can_stream()) throw_input_error(cannot_stream_message(renderer));
  });
}

std::string renderer_list() {
  constexpr int kNameWidth = 18;
  const RendererRegistry registry = all_renderers();
  std::ostringstream out;
  for (const std::string& name : registry.names()) {
    out << "  " << std::left << std::setw(kNameWidth) << name << registry.description(name) << "\n"
        << registry.create(name)->options().help(std::string(2 + kNameWidth + 2, ' ') +
                                                 "--option ");
  }
  return out.str();
}

}  // namespace rvr

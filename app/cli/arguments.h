// SPDX-License-Identifier: Apache-2.0
#pragma once
// The command line's text turned into settings, and the help texts main.cpp shows. Bad text
// throws InputError naming the option and the value.
#include <string>
#include <utility>

#include "common/render/renderer.h"
#include "common/util/error.h"

namespace rvr {

// "1920x1080" -> {1920, 1080}; throws InputError naming the value.
std::pair<int, int> parse_size(const std::string& text);
// "key=value" -> settings.options[key] = value; a key given twice is an InputError (the
// renderer checks keys and values against its options() table when it renders).
void parse_option(const std::string& text, RenderSettings& settings);
LineAlgorithm parse_line_algorithm(const std::string& text);
ShadingMode parse_shading(const std::string& text);

// --repeat N: 1 to 1000. Throws InputError naming the value.
void check_repeat(int repeat);
// --warmup W: 0 to 1000. Throws InputError naming the value.
void check_warmup(int warmup);

// Runs `check` and turns an InputError it throws into a UsageError: the value came from the
// command line, which was misused (exit 2).
template <class Check>
auto as_usage_error(Check&& check) {
  try {
    return check();
  } catch (const UsageError&) {
    throw;
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

// The settings of `rvr render` checked before any work, each failure a UsageError: ranges
// (size, spp, threads), the renderer's name and --option keys, and whether each option
// applies to it (--deferred and --wireframe are raster options, --shadows a ray caster's,
// --stream a rasterizer's).
void check_render_command_line(const std::string& renderer, const RenderSettings& settings,
                               bool stream);

// Every renderer with its description and the --option knobs of its options() table.
std::string renderer_list();

}  // namespace rvr

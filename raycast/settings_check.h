#pragma once
// The settings every ray caster checks before it renders: options it knows, settings it can
// honour. Anything else is an InputError naming the value and the valid choices.
#include <initializer_list>
#include <string>
#include <string_view>

#include "common/renderer.h"

namespace rvr::raycast {

// Throws InputError when the size is refused (common/frame.h), an option key is not in
// `known_options`, or a raster-only setting (wireframe) is asked for. `deferred` is accepted:
// a ray caster shades only the visible hit of each sample, which is what deferred means.
void check_settings(const RenderSettings& settings, std::string_view renderer,
                    std::initializer_list<std::string_view> known_options);

// The value of option `key`, `fallback` when absent; throws InputError naming the value and
// listing `allowed` when it is not one of them.
std::string option_choice(const RenderSettings& settings, std::string_view renderer,
                          std::string_view key, std::string_view fallback,
                          std::initializer_list<std::string_view> allowed);

}  // namespace rvr::raycast

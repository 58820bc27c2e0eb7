// SPDX-License-Identifier: Apache-2.0
#pragma once
// The settings every ray caster checks before it renders: options it knows, settings it can
// honour. Anything else is an InputError naming the value and the valid choices.
#include "common/render/renderer.h"
#include "common/util/options.h"

namespace rvr::raycast {

// Throws InputError when the size is refused (common/frame/frame.h), an option is not in the
// renderer's options() table or has a value the table does not allow (common/util/options.h), or
// a raster-only setting (wireframe) is asked for; returns the options' values. `deferred` is
// accepted: a ray caster shades only the visible hit of each sample, which is what deferred
// means.
OptionValues check_settings(const RenderSettings& settings, const Renderer& renderer);

}  // namespace rvr::raycast

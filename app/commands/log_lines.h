// SPDX-License-Identifier: Apache-2.0
#pragma once
// The lines the rendering subcommands print besides their results: a scene's load warnings,
// and a render's one-line summary.
#include <iosfwd>
#include <string_view>

#include "app/commands/render_repeated.h"

namespace rvr {

// Each of the scene's load warnings as a line "rvr: warning: ..." on `err`.
void print_load_warnings(const Scene& scene, std::ostream& err);

// "raster:tiled: build 9.97 ms render 5.99 ms, memory peak 21.9 MiB"
void print_summary(std::ostream& log, std::string_view renderer, const RenderResult& result);

}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
#pragma once
// The lines the rendering subcommands print besides their results: a scene's load warnings,
// a frame that shows nothing, and a render's one-line summary.
#include <cstdint>
#include <iosfwd>
#include <string_view>

#include "app/commands/render_repeated.h"
#include "common/scene/load_warnings.h"

namespace rvr {

// Each of the scene's load warnings as a line "rvr: warning: ..." on `err`.
void print_load_warnings(const Scene& scene, std::ostream& err);

// Whether any sample of `frame` sees a triangle.
bool covers_any_sample(const Frame& frame);

// A frame of a scene with triangles in which no sample sees one (every triangle edge-on,
// degenerate, culled or outside the view) is rarely what was meant: a warning on `err`, or
// an InputError under --strict. A scene of no triangles (a JSON scene's "allow_empty") is
// empty as asked, and says nothing.
void warn_if_nothing_covered(const Frame& frame, uint64_t triangles, std::string_view scene,
                             const LoadOptions& load, std::ostream& err);

// "raster:tiled: build 9.97 ms render 5.99 ms, memory peak 21.9 MiB"
void print_summary(std::ostream& log, std::string_view renderer, const RenderResult& result);

}  // namespace rvr

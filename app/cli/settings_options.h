// SPDX-License-Identifier: Apache-2.0
#pragma once
// The render settings on the command line: one set of options, help texts and checks for
// every subcommand that takes them (render, compare, info and the viz views), each adding the
// ones that apply to it. A bad value is a misused command line (UsageError, exit 2) with the
// same message under every subcommand.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "app/cli/progress_line.h"
#include "common/render/renderer.h"
#include "common/scene/load_warnings.h"

namespace rvr {

// Which options a subcommand takes besides --size.
struct SettingsScope {
  bool spp = true;                // --spp
  bool threads = false;           // --threads
  bool renderer_options = false;  // --option KEY=VALUE
  // What rendering a scene takes: --shading, --shadows, --cull, --deferred, --wireframe,
  // --max-memory, --progress and --no-progress (and --threads and --option).
  bool rendering = false;
};

class SettingsOptions {
 public:
  // Adds the options to `app`, bound to `settings` (--spp, --threads and the flags directly;
  // the rest as text until apply()) and, when given, --strict to `load`.
  void add_to(CLI::App& app, RenderSettings& settings, const SettingsScope& scope,
              const std::string& default_size = "800x600", LoadOptions* load = nullptr);
  // After parsing: fills `settings` from the text options and checks their ranges; returns
  // whether --shading was given. Throws UsageError for a bad value. --threads beyond what the
  // machine runs at once (which TBB would ignore, in a paragraph of its own) is lowered to
  // it, with a note on stderr.
  bool apply(RenderSettings& settings) const;
  ProgressMode progress_mode() const;

 private:
  std::string size_;
  std::string shading_;
  std::string wireframe_;
  std::vector<std::string> options_;
  std::string max_memory_;
  bool progress_ = false, no_progress_ = false;
};

}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
#include "app/commands/scene_within_budget.h"

#include <optional>

#include "common/render/memory_budget.h"
#include "common/scene/scene_loader.h"
#include "common/scene/scene_size.h"

namespace rvr {

Scene load_scene_within_budget(const std::string& source,
                               const std::vector<const Renderer*>& renderers,
                               const RenderSettings& settings, const LoadOptions& load) {
  auto check = [&](const EstimatedScene& estimated) {
    for (const Renderer* r : renderers) check_memory_budget(*r, estimated, settings);
  };
  if (const std::optional<SceneSize> size = scene_size_from_name(source))
    check(in_memory_scene(*size));
  Scene scene = load_scene(source, within_reading_limit(load, settings));
  check(loaded_scene(scene));
  return scene;
}

}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
#include "common/scene/scene_size.h"

#include <memory>

#include "common/scene/generators.h"

namespace rvr {

std::optional<SceneSize> scene_size_from_name(const std::string& source) {
  if (!source.starts_with("gen:")) return std::nullopt;
  const std::unique_ptr<Generator> generator = make_generator(source);
  return SceneSize{generator->triangle_count(), generator->vertex_count()};
}

}  // namespace rvr

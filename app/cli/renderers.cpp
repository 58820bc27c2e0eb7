// SPDX-License-Identifier: Apache-2.0
#include "app/cli/renderers.h"

#include "raster/register.h"
#include "raycast/register.h"
#ifdef RVR_WITH_GL
#include "gl/register.h"
#endif

namespace rvr {

RendererRegistry all_renderers() {
  RendererRegistry registry;
  raycast::register_renderers(registry);
  raster::register_renderers(registry);
#ifdef RVR_WITH_GL
  gl::register_renderers(registry);  // where the build found OSMesa (CMakeLists.txt)
#endif
  return registry;
}

}  // namespace rvr

#include "app/renderers.h"

#include "raster/register.h"
#include "raycast/register.h"

namespace rvr {

RendererRegistry all_renderers() {
  RendererRegistry registry;
  raycast::register_renderers(registry);
  raster::register_renderers(registry);
  return registry;
}

}  // namespace rvr

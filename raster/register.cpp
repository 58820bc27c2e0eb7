#include "raster/register.h"

namespace rvr::raster {
void register_renderers(RendererRegistry& registry) { (void)registry; }
}  // namespace rvr::raster

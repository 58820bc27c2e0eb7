#include "raycast/register.h"

namespace rvr::raycast {
void register_renderers(RendererRegistry& registry) { (void)registry; }
}  // namespace rvr::raycast

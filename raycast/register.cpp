// SPDX-License-Identifier: Apache-2.0
#include "raycast/register.h"

#include "raycast/renderers.h"

namespace rvr::raycast {

void register_renderers(RendererRegistry& registry) {
  registry.add("raycast:brute",
               "ray casting, every triangle per ray (watertight test; the teaching path)",
               [] { return make_brute_renderer(); });
  registry.add("raycast:grid", "ray casting through a uniform grid, Amanatides-Woo 3D-DDA",
               [] { return make_grid_renderer(); });
  registry.add("raycast:embree", "ray casting with Embree's BVH, packets over 16x16 tiles",
               [] { return make_embree_renderer(); });
}

}  // namespace rvr::raycast

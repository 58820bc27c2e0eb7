// SPDX-License-Identifier: Apache-2.0
#pragma once
// The ray casters behind the common Renderer interface (registered in register.cpp).
#include <memory>

#include "common/render/renderer.h"

namespace rvr::raycast {

// raycast:brute: every triangle per ray, the lecture's loop as written.
std::unique_ptr<Renderer> make_brute_renderer();
// raycast:grid: a uniform grid marched with Amanatides-Woo's 3D-DDA.
std::unique_ptr<Renderer> make_grid_renderer();
// raycast:embree: Embree's BVH, packets over tiles, threads.
std::unique_ptr<Renderer> make_embree_renderer();

}  // namespace rvr::raycast

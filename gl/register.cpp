// SPDX-License-Identifier: Apache-2.0
#include "gl/register.h"

#include "gl/gl_renderer.h"

namespace rvr::gl {

void register_renderers(RendererRegistry& registry) {
  registry.add(kRendererName,
               "OpenGL 4.5 through Mesa's llvmpipe (OSMesa): the witness, same camera, samples "
               "and shading",
               [] { return make_gl_renderer(); });
}

}  // namespace rvr::gl

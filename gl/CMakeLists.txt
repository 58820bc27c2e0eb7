# SPDX-License-Identifier: Apache-2.0
# gl/: the witness, gl:llvmpipe: the scene through OpenGL 4.5 on Mesa's llvmpipe (OSMesa).
# Depends on common/ only. Added by the top-level CMakeLists.txt where OSMesa is found.
#   context        the process's one OSMesa context and its lock
#   programs       the GLSL (shade() written for GL) and its compilation
#   sample_positions  llvmpipe's multisample positions against ours
#   texture_buffers  the scene's arrays as texture buffers (materials, textures, mesh)
#   gl_frame       the witness's upload, framebuffers, draw, resolve and readback
#   app_frame      the scene drawn as an application draws it: the performance peer
#   gl_renderer    the Renderer; register: its registry entry
add_library(rvr_gl
  app_frame.cpp
  context.cpp
  gl_frame.cpp
  gl_renderer.cpp
  programs.cpp
  register.cpp
  sample_positions.cpp
  texture_buffers.cpp
)
target_link_libraries(rvr_gl PUBLIC rvr_common PRIVATE PkgConfig::OSMESA)

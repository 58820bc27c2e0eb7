// SPDX-License-Identifier: Apache-2.0
#pragma once
// The scene's arrays as GL texture buffers, bound to the texture units of programs.h, their
// bytes booked in a Stats ledger under SceneGeometry. Both of gl/'s frames read the
// materials and textures this way; the witness (gl_frame.h) its whole mesh too.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/render/stats.h"
#include "common/scene/scene.h"
#include "common/util/memory_booking.h"
#include "gl/gl_api.h"
#include "gl/gl_objects.h"

namespace rvr::gl {

// The bytes TextureBuffers::add books for `bytes` of data (one zero texel when empty).
uint64_t texture_buffer_bytes(uint64_t bytes);
// The bytes add_materials books for a scene with these triangles, materials, textures and
// texels in all.
uint64_t material_buffers_bytes(uint64_t triangles, uint64_t materials, uint64_t textures,
                                uint64_t texels);

class TextureBuffers {
 public:
  // Each buffer's GL objects and booking go with it.
  explicit TextureBuffers(Stats& stats) : stats_(stats) {}

  // `bytes` of `data` as texture buffer `unit` in `format` (one zero texel when empty: GL has
  // no empty texture buffer to bind, and nothing reads it).
  void add(int unit, GLenum format, const void* data, size_t bytes);
  // The whole of `values` so.
  template <class T, class Allocator>
  void add(int unit, GLenum format, const std::vector<T, Allocator>& values) {
    add(unit, format, values.data(), values.size() * sizeof(T));
  }
  // Per triangle its material; per material (kd, ns), (ks, texture index); per texture
  // (first texel, width, height); every texture's texels.
  void add_materials(const Scene& scene);
  void bind() const;  // every unit added, each to its texture unit

 private:
  struct Buffer {
    int unit = 0;
    GlBuffer buffer;
    GlTexture texture;
    MemoryBooking booking;  // under SceneGeometry
  };
  Stats& stats_;
  std::vector<Buffer> buffers_;
};

// The most texels any of the scene's arrays needs in one texture buffer, for the
// GL_MAX_TEXTURE_BUFFER_SIZE check: indices, vertices, texels.
uint64_t largest_texture_buffer(const Scene& scene);

}  // namespace rvr::gl

// SPDX-License-Identifier: Apache-2.0
#include "gl/texture_buffers.h"

#include <algorithm>
#include <array>
#include <utility>

#include "gl/programs.h"

namespace rvr::gl {

namespace {
const std::array<uint32_t, 4> kZero{};
}  // namespace

uint64_t texture_buffer_bytes(uint64_t bytes) { return bytes ? bytes : sizeof kZero; }

uint64_t material_buffers_bytes(uint64_t triangles, uint64_t materials, uint64_t textures,
                                uint64_t texels) {
  return texture_buffer_bytes(triangles * sizeof(uint32_t)) +
         texture_buffer_bytes(materials * 2 * sizeof(glm::vec4)) +
         texture_buffer_bytes(textures * sizeof(glm::ivec4)) +
         texture_buffer_bytes(texels * sizeof(glm::vec3));
}

void TextureBuffers::add(int unit, GLenum format, const void* data, size_t bytes) {
  if (bytes == 0) {
    data = kZero.data();
    bytes = sizeof kZero;
  }
  Buffer b;
  b.unit = unit;
  b.buffer = GlBuffer::make();
  glBindBuffer(GL_TEXTURE_BUFFER, b.buffer.get());
  glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(bytes), data, GL_STATIC_DRAW);
  b.texture = GlTexture::make();
  glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_BUFFER, b.texture.get());
  glTexBuffer(GL_TEXTURE_BUFFER, format, b.buffer.get());
  b.booking = MemoryBooking(stats_.memory, MemoryCategory::SceneGeometry, int64_t(bytes));
  buffers_.push_back(std::move(b));
}

void TextureBuffers::add_materials(const Scene& scene) {
  add(unit::kTriangleMaterials, GL_R32UI, scene.mesh.materials);
  std::vector<glm::vec4> materials;  // (kd, ns), (ks, texture index)
  for (const Material& m : scene.materials) {
    materials.emplace_back(m.kd, m.ns);
    materials.emplace_back(m.ks, float(m.kd_texture));
  }
  add(unit::kMaterials, GL_RGBA32F, materials);
  std::vector<glm::ivec4> table;  // (first texel, width, height, 0)
  std::vector<glm::vec3> texels;
  for (const Texture& t : scene.textures) {
    table.emplace_back(int(texels.size()), t.width, t.height, 0);
    texels.insert(texels.end(), t.texels.begin(), t.texels.end());
  }
  add(unit::kTextureTable, GL_RGBA32I, table);
  add(unit::kTexels, GL_RGB32F, texels);
}

void TextureBuffers::bind() const {
  for (const Buffer& b : buffers_) {
    glActiveTexture(GLenum(GL_TEXTURE0 + b.unit));
    glBindTexture(GL_TEXTURE_BUFFER, b.texture.get());
  }
}

uint64_t largest_texture_buffer(const Scene& scene) {
  uint64_t texels = 0;
  for (const Texture& t : scene.textures) texels += t.texels.size();
  return std::max(
      {3 * uint64_t(scene.mesh.triangle_count()), uint64_t(scene.mesh.vertex_count()), texels});
}

}  // namespace rvr::gl

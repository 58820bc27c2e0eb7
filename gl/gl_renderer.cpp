// SPDX-License-Identifier: Apache-2.0
#include "gl/gl_renderer.h"

#include <optional>
#include <string>

#include "gl/context.h"
#include "gl/gl_frame.h"
#include "gl/texture_buffers.h"

namespace rvr::gl {

namespace {

class GlRenderer final : public Renderer {
 public:
  std::string_view name() const override { return kRendererName; }

  void render_into(const Scene& scene, const RenderSettings& settings, Stats& stats,
                   Frame& frame) const override {
    options().parse(settings.options, name());  // it has none: any key is an error
    check_render_settings(settings);            // before anything is made from them
    const ContextLock lock(settings.threads);
    std::optional<GlFrame> gl_frame;
    {
      PhaseTimer timer(stats, Phase::Build);
      gl_frame.emplace(lock, scene, settings, stats);
    }
    {
      PhaseTimer timer(stats, Phase::Render);
      gl_frame->draw();
    }
    gl_frame->read(frame);

    const size_t triangles = scene.mesh.triangle_count();
    stats.add(counter::kSamples, uint64_t(settings.width) * settings.height * settings.spp);
    stats.add(counter::kTrianglesIn, triangles);
    if (settings.cull_backfaces)
      stats.add(counter::kTrianglesCulled, triangles - gl_frame->triangles_drawn());
    stats.add(counter::kDepthTestsPassed, gl_frame->samples_passed());
    const ContextInfo& info = lock.info();
    stats.text["gl_renderer"] = info.renderer;
    stats.text["gl_version"] = info.version;
    stats.text["lp_num_threads"] =
        info.lp_num_threads < 0 ? "unset (one per core)" : std::to_string(info.lp_num_threads);
  }

  MemoryEstimate estimate_memory(const EstimatedScene& scene,
                                 const RenderSettings& settings) const override {
    // The mesh and the Frame the attachments are read into.
    MemoryEstimate e = mesh_and_frame_estimate(scene, settings);
    // The texture buffers (GlFrame::upload) hold the mesh's arrays, a clip position (vec4) per
    // vertex, the materials and textures (before loading: one material, no texture, uvs per
    // vertex) and, culling, the kept triangles.
    const uint64_t triangles = scene.size.triangles, vertices = scene.size.vertices;
    const Scene* loaded = scene.loaded;
    uint64_t texels = 0;
    if (loaded)
      for (const Texture& t : loaded->textures) texels += t.texels.size();
    e.scene_bytes +=
        texture_buffer_bytes(triangles * sizeof(glm::uvec3)) +
        texture_buffer_bytes(vertices * sizeof(glm::vec3)) +
        texture_buffer_bytes((loaded ? loaded->mesh.normals.size() : vertices) *
                             sizeof(glm::vec3)) +
        texture_buffer_bytes(vertices * sizeof(glm::vec4)) +
        texture_buffer_bytes((loaded ? loaded->mesh.uvs.size() : vertices) * sizeof(glm::vec2)) +
        material_buffers_bytes(triangles, loaded ? loaded->materials.size() : 1,
                               loaded ? loaded->textures.size() : 0, texels) +
        texture_buffer_bytes(settings.cull_backfaces ? triangles * sizeof(uint32_t) : 0);
    // GL's attachments, and the resolve pass's targets at spp > 1.
    e.framebuffer_bytes +=
        render_samples(settings) *
        uint64_t(kDrawBytesPerSample + (settings.spp > 1 ? kResolveBytesPerSample : 0));
    return e;
  }
};

}  // namespace

std::unique_ptr<Renderer> make_gl_renderer() { return std::make_unique<GlRenderer>(); }

}  // namespace rvr::gl

#include "gl/gl_renderer.h"

#include <optional>
#include <string>

#include "gl/context.h"
#include "gl/gl_frame.h"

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

  MemoryEstimate estimate_memory(size_t triangles, size_t vertices,
                                 const RenderSettings& settings) const override {
    MemoryEstimate e;
    // Texture buffers: positions, normals, uvs, clip positions per vertex; indices, material
    // per triangle.
    e.scene_bytes = vertices * (12 + 12 + 8 + 16) + triangles * (12 + 4);
    const uint64_t samples = uint64_t(settings.width) * settings.height * settings.spp;
    // GL's attachments (and resolve targets at spp > 1), then the Frame they are read into.
    e.framebuffer_bytes =
        samples * ((16 + 4 + 4 + 4) + (settings.spp > 1 ? 16 + 4 + 4 : 0) + (12 + 4 + 4));
    return e;
  }
};

}  // namespace

std::unique_ptr<Renderer> make_gl_renderer() { return std::make_unique<GlRenderer>(); }

}  // namespace rvr::gl

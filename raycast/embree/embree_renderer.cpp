// SPDX-License-Identifier: Apache-2.0
// raycast:embree, the renderer: its options, its render (settings, the BVH over the kept
// triangles, then the frame through the tile driver) and its memory estimate.
#include "raycast/embree/embree_renderer.h"

#include <memory>
#include <string>
#include <vector>

#include "common/render/culling.h"
#include "common/render/memory_estimate.h"
#include "common/util/parallel.h"
#include "raycast/renderers.h"
#include "raycast/settings_check.h"

namespace rvr::raycast {

namespace {

// Option mode's values: the names of the modes' table.
std::vector<std::string> mode_choices() {
  std::vector<std::string> names;
  for (EmbreeMode mode : embree_modes()) names.emplace_back(to_string(mode));
  return names;
}

class EmbreeRenderer final : public Renderer {
 public:
  std::string_view name() const override { return "raycast:embree"; }

  const OptionTable& options() const override {
    static const OptionTable table(
        "option",
        {choice_option("quality", "medium", {"low", "medium", "high"}, "the BVH build quality"),
         choice_option("mode", std::string(to_string(kDefaultEmbreeMode)), mode_choices(),
                       "how rays are traced: packets of the native width or of 4, 8 or 16, "
                       "rtcIntersect1M over a tile, one by one, or one by one in a shuffled "
                       "pixel order (no tiles)")});
    return table;
  }

  void render_into(const Scene& scene, const RenderSettings& settings, Stats& stats,
                   Frame& frame) const override {
    // Step 1: settings and options.
    const OptionValues option_values = check_settings(settings, *this);
    // Embree does not report how many triangles a ray was tested against: its cost is time,
    // per tile (common/render/cost_measure.h).
    resolve_cost_measure(name(), settings.cost_measure, {CostMeasure::TileTime});
    const RTCBuildQuality quality = parse_build_quality(option_values.choice("quality"));
    const EmbreeMode mode = parse_embree_mode(option_values.choice("mode"));
    const Camera camera = make_camera(scene, settings);

    // Step 2: the BVH over the kept triangles, its memory booked through Embree's monitor.
    std::unique_ptr<EmbreeScene> accel;
    {
      PhaseTimer timer(stats, Phase::Build);
      const std::vector<uint32_t> triangles =
          kept_triangles(scene.mesh, camera.eye(), settings.cull_backfaces, stats);
      accel = std::make_unique<EmbreeScene>(scene.mesh, triangles, quality,
                                            resolve_thread_count(settings.threads), &stats.memory);
    }

    // Step 3: trace and shade every tile.
    const EmbreeFrameJob job(*accel, scene, settings, mode);
    frame.resize_for_overwrite(settings.width, settings.height, settings.spp, settings.collect_cost,
                               &stats.memory);
    {
      PhaseTimer timer(stats, Phase::Render);
      render_embree_frame(job, frame, stats);
    }
  }

  MemoryEstimate estimate_memory(const EstimatedScene& scene,
                                 const RenderSettings& settings) const override {
    MemoryEstimate e = mesh_and_frame_estimate(scene, settings);
    const uint64_t triangles = scene.size.triangles, vertices = scene.size.vertices;
    // Embree's copies of vertices (12 bytes each) and indices (12), plus the BVH and its leaves,
    // per triangle above what the memory monitor reports on the bunny and on every generator
    // from 500 to 1M triangles (tests/app/test_memory_estimates.cpp; bench/raycast/README.md).
    constexpr uint64_t kEmbreeBytesPerTriangle = 130;
    e.acceleration_bytes =
        uint64_t(vertices) * 12 + uint64_t(triangles) * (12 + kEmbreeBytesPerTriangle);
    // mode=shuffled holds its pixel order beside the frame: 4 bytes a pixel.
    const auto mode = settings.options.find("mode");
    if (mode != settings.options.end() && mode->second == to_string(EmbreeMode::Shuffled))
      e.framebuffer_bytes +=
          uint64_t(settings.width) * uint64_t(settings.height) * sizeof(uint32_t);
    return e;
  }
};

}  // namespace

std::unique_ptr<Renderer> make_embree_renderer() { return std::make_unique<EmbreeRenderer>(); }

}  // namespace rvr::raycast

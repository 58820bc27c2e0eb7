// SPDX-License-Identifier: Apache-2.0
#include "common/render/culling.h"
#include "common/render/memory_estimate.h"
#include "raycast/brute.h"
#include "raycast/renderers.h"
#include "raycast/settings_check.h"

namespace rvr::raycast {

namespace {

class BruteRenderer final : public Renderer {
 public:
  std::string_view name() const override { return "raycast:brute"; }

  void render_into(const Scene& scene, const RenderSettings& settings, Stats& stats,
                   Frame& frame) const override {
    check_settings(settings, *this);
    resolve_cost_measure(name(), settings.cost_measure, {CostMeasure::RayTriangleTests});
    const Camera camera = make_camera(scene, settings);

    // The "acceleration structure" of brute force is the list of triangles to test.
    std::vector<uint32_t> triangles;
    {
      PhaseTimer timer(stats, Phase::Build);
      triangles = kept_triangles(scene.mesh, camera.eye(), settings.cull_backfaces, stats);
    }
    const BruteTracer tracer(scene.mesh, std::move(triangles));
    stats.memory.add(MemoryCategory::Scratch, int64_t(tracer.bytes()));
    cast_frame(scene, camera, settings, tracer, stats, false, frame);
    stats.memory.release(MemoryCategory::Scratch, int64_t(tracer.bytes()));
  }

  MemoryEstimate estimate_memory(const EstimatedScene& scene,
                                 const RenderSettings& settings) const override {
    MemoryEstimate e = mesh_and_frame_estimate(scene, settings);
    e.scratch_bytes = scene.size.triangles * sizeof(uint32_t);  // the kept-triangle list
    return e;
  }
};

}  // namespace

std::unique_ptr<Renderer> make_brute_renderer() { return std::make_unique<BruteRenderer>(); }

}  // namespace rvr::raycast

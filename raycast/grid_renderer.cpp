// SPDX-License-Identifier: Apache-2.0
#include "common/render/culling.h"
#include "common/render/memory_estimate.h"
#include "raycast/grid.h"
#include "raycast/renderers.h"
#include "raycast/settings_check.h"

namespace rvr::raycast {

namespace {

class GridRenderer final : public Renderer {
 public:
  std::string_view name() const override { return "raycast:grid"; }

  const OptionTable& options() const override {
    static const OptionTable table("option",
                                   {real_option_above("density", kDefaultGridDensity, 0.0f, 64.0f,
                                                      "lambda, grid cells per triangle")});
    return table;
  }

  void render_into(const Scene& scene, const RenderSettings& settings, Stats& stats,
                   Frame& frame) const override {
    const float density = check_settings(settings, *this).real("density");
    resolve_cost_measure(name(), settings.cost_measure,
                         {CostMeasure::RayTriangleTests, CostMeasure::GridCells});
    const Camera camera = make_camera(scene, settings);

    std::unique_ptr<UniformGrid> grid;
    {
      PhaseTimer timer(stats, Phase::Build);
      const std::vector<uint32_t> triangles =
          kept_triangles(scene.mesh, camera.eye(), settings.cull_backfaces, stats);
      grid = std::make_unique<UniformGrid>(scene.mesh, triangles, density);
    }
    stats.memory.add(MemoryCategory::AccelerationStructure, int64_t(grid->bytes()));
    cast_frame(scene, camera, settings, *grid, stats, true, frame);
    stats.memory.release(MemoryCategory::AccelerationStructure, int64_t(grid->bytes()));
  }

  MemoryEstimate estimate_memory(const EstimatedScene& scene,
                                 const RenderSettings& settings) const override {
    MemoryEstimate e = mesh_and_frame_estimate(scene, settings);
    // the density asked for, checked as a render checks it (other options are not ours here)
    const auto given = settings.options.find("density");
    const float density =
        given == settings.options.end()
            ? kDefaultGridDensity
            : options().parse({{given->first, given->second}}, name()).real("density");
    // A loaded mesh's grid counted as it would be built; before loading, lambda * N cell
    // offsets and about 4 references per triangle (a small triangle's box overlaps a few
    // cells at lambda = 2), 4 bytes each.
    e.acceleration_bytes = scene.loaded
                               ? grid_bytes(scene.loaded->mesh, density)
                               : (uint64_t(double(density) * double(scene.size.triangles)) + 1 +
                                  scene.size.triangles * 4) *
                                     sizeof(uint32_t);
    return e;
  }
};

}  // namespace

std::unique_ptr<Renderer> make_grid_renderer() { return std::make_unique<GridRenderer>(); }

}  // namespace rvr::raycast

// SPDX-License-Identifier: Apache-2.0
#pragma once
// The ray caster's outer loops, shared by raycast:brute and raycast:grid:
//
//   frame:  for each tile of the image (in parallel, common/util/parallel.h)
//   tile:     for each pixel of the tile
//   pixel:      for each sample: the camera ray, the closest hit, shadow rays, shade(), store
//
// The inner loop (which triangles a ray is tested against) is the Tracer's: brute force tests
// all of them, the grid only those in the cells the ray marches through. A Tracer provides
//
//   void closest_hit(const Ray& ray, Hit& hit, RayCounters& counters) const;
//   bool occluded(const ShadowRay& ray, RayCounters& counters) const;
//
// called directly (a template, no virtual call per sample). A sample depends only on the scene,
// the camera and its position, so the image is bit-identical for any thread count.
#include <cstdint>
#include <span>
#include <vector>

#include "common/frame/frame.h"
#include "common/render/renderer.h"
#include "common/render/stats.h"
#include "common/render/tiles.h"
#include "common/scene/scene.h"
#include "common/shading/hit.h"
#include "common/shading/shading.h"
#include "common/util/parallel.h"
#include "common/view/camera.h"
#include "common/view/samples.h"
#include "raycast/shadow_ray.h"

namespace rvr::raycast {

// One worker's counters, padded to a cache line so that workers never share one.
struct alignas(64) RayCounters {
  uint64_t rays = 0;         // camera rays
  uint64_t shadow_rays = 0;  // one per light per hit, when shadows are on
  uint64_t tests = 0;        // ray-triangle tests, camera and shadow rays together
  uint64_t cells = 0;        // grid cells visited (grid only)
  uint64_t shaded = 0;       // samples that hit something and were shaded
};

// Adds the workers' counters to the stats (summed in worker order: integers, so exact).
void add_counters(Stats& stats, std::span<const RayCounters> workers, uint64_t samples,
                  bool with_cells);

// Fills visibility[i] (1 lit, 0 shadowed) for each light of the context, with `occluded`
// deciding a shadow ray. The same rays for every ray caster (raycast/shadow_ray.h).
template <class Occluded>
void light_visibility(const ShadingContext& shading, const TriangleMesh& mesh, const Hit& hit,
                      float offset, Occluded&& occluded, float* visibility) {
  const SurfacePoint surface = surface_point(mesh, hit.triangle, hit.b1, hit.b2);
  for (size_t i = 0; i < shading.lights.size(); ++i) {
    const ShadowRay ray =
        make_shadow_ray(shading.lights[i], surface.position, surface.normal, offset);
    visibility[i] = occluded(ray) ? 0.0f : 1.0f;
  }
}

// Everything a pixel needs, constant over the frame.
template <class Tracer>
struct CastJob {
  const Scene& scene;
  const Camera& camera;
  const ShadingContext& shading;
  const Tracer& tracer;
  std::span<const glm::ivec2> pattern;  // the spp sample offsets
  bool shadows;
  float shadow_offset;
  bool cost_counts_cells;  // Frame::cost: grid cells visited, else ray-triangle tests
  Frame& frame;
};

// Pixel: every sample of pixel (x, y).
template <class Tracer>
void cast_pixel(const CastJob<Tracer>& job, int x, int y, RayCounters& counters,
                std::vector<float>& visibility) {
  Frame& frame = job.frame;
  for (int s = 0; s < frame.spp; ++s) {
    const size_t sample = frame.index(x, y, s);
    const uint64_t& counted = job.cost_counts_cells ? counters.cells : counters.tests;
    const uint64_t counted_before = counted;

    // Step 1: the camera ray through the sample, valid between the near and far planes.
    const Ray ray = job.camera.ray_through(sample_position(x, y, job.pattern[s]));
    ++counters.rays;

    // Step 2: the closest hit, by the tracer's loop over triangles.
    Hit hit;
    job.tracer.closest_hit(ray, hit, counters);

    if (hit.valid()) {
      // Step 3: shadow rays, one per light, when asked for.
      const Triangle triangle = job.scene.mesh.triangle(hit.triangle);
      const float* lit = nullptr;
      if (job.shadows) {
        light_visibility(
            job.shading, job.scene.mesh, hit, job.shadow_offset,
            [&](const ShadowRay& shadow_ray) { return job.tracer.occluded(shadow_ray, counters); },
            visibility.data());
        counters.shadow_rays += job.shading.lights.size();
        lit = visibility.data();
      }
      // Step 4: shade and store; a miss keeps the background the frame was filled with.
      frame.store(sample, hit, shade(job.shading, triangle, hit, lit));
      ++counters.shaded;
    }
    if (!frame.cost.empty()) frame.cost[sample] = uint32_t(counted - counted_before);
  }
}

// Tile: its pixels, row by row.
template <class Tracer>
void cast_tile(const CastJob<Tracer>& job, const Tile& tile, RayCounters& counters,
               std::vector<float>& visibility) {
  for (int y = tile.y0; y < tile.y1; ++y)
    for (int x = tile.x0; x < tile.x1; ++x) cast_pixel(job, x, y, counters, visibility);
}

// Frame: resets it, casts every tile on settings.threads threads, books the counters.
template <class Tracer>
void cast_frame(const Scene& scene, const Camera& camera, const RenderSettings& settings,
                const Tracer& tracer, Stats& stats, bool with_cells, Frame& frame) {
  const ShadingContext shading = make_shading_context(scene, camera, settings.shading);
  frame.reset(settings.width, settings.height, settings.spp, shading.background,
              settings.collect_cost, &stats.memory);
  const CastJob<Tracer> job{scene,
                            camera,
                            shading,
                            tracer,
                            sample_pattern_sixteenths(settings.spp),
                            settings.shadows,
                            shadow_offset(scene.bounds()),
                            settings.cost_measure == CostMeasure::GridCells,
                            frame};

  const int threads = resolve_thread_count(settings.threads);
  std::vector<RayCounters> counters(static_cast<size_t>(threads));
  std::vector<std::vector<float>> visibility(static_cast<size_t>(threads),
                                             std::vector<float>(shading.lights.size(), 1.0f));
  {
    PhaseTimer timer(stats, Phase::Render);
    for_each_tile(
        frame.width, frame.height, threads,
        [&](const Tile& tile, int worker) {
          cast_tile(job, tile, counters[size_t(worker)], visibility[size_t(worker)]);
        },
        kTileSize, settings.progress);
  }
  add_counters(stats, counters, frame.sample_count(), with_cells);
}

}  // namespace rvr::raycast

// SPDX-License-Identifier: Apache-2.0
#pragma once
// The interface both renderer folders implement. One virtual call per frame; everything
// per pixel or per triangle below it is free functions and templates.
#include <memory>
#include <string>
#include <string_view>

#include "common/frame/frame.h"
#include "common/render/cost_measure.h"
#include "common/render/memory_estimate.h"
#include "common/render/stats.h"
#include "common/scene/scene.h"
#include "common/util/options.h"

namespace rvr {

class RenderProgress;  // common/render/render_progress.h
class TriangleStream;

enum class LineAlgorithm { None, Naive, Dda, Bresenham };

struct RenderSettings {
  int width = 800;
  int height = 600;
  int spp = 1;  // 1, 4 or 16 (common/view/samples.h)
  ShadingMode shading = ShadingMode::Phong;
  int threads = 0;              // 0: every core; 1: the calling thread only
  bool shadows = false;         // one shadow ray per light (ray casters only)
  bool cull_backfaces = false;  // in every renderer alike, when asked
  bool deferred = false;        // raster: shade once per sample after visibility
  bool collect_cost = false;    // fill Frame::cost
  CostMeasure cost_measure = CostMeasure::Default;  // what it counts (common/render/cost_measure.h)
  LineAlgorithm wireframe = LineAlgorithm::None;    // raster: draw edges over the image
  // The most bytes a render may expect to need (common/render/memory_budget.h); 0: 80% of memory.
  uint64_t max_memory_bytes = 0;
  // Renderer-specific knobs, e.g. {"quality", "high"} for Embree, checked against the
  // renderer's options() table: unknown keys and bad values are errors.
  OptionText options;
  // Where the renderer counts the units of its frame done (tiles or triangles, never
  // samples), for a display on another thread; null: nobody watches, nothing is counted.
  RenderProgress* progress = nullptr;
};

inline constexpr int kMaxThreads = 1024;

// Throws InputError for a frame size, spp or thread count out of range (before anything is
// allocated from them).
void check_render_settings(const RenderSettings& settings);

// The camera a render uses: the scene's, at the settings' size. Checks the settings first.
Camera make_camera(const Scene& scene, const RenderSettings& settings);

// Why a ray caster refuses a stream; the one wording for every renderer that cannot.
std::string cannot_stream_message(std::string_view renderer);

class Renderer {
 public:
  virtual ~Renderer() = default;
  virtual std::string_view name() const = 0;
  // The KEY=VALUE knobs it takes in RenderSettings::options (--option), declared once: its
  // render parses them with this table, and help texts are written from it. Default: none.
  virtual const OptionTable& options() const;

  // Renders the scene into `frame`, reusing its buffers where their memory suffices (what a
  // renderer drawing frame after frame does, as a real-time renderer or OpenGL keeps its
  // framebuffer: benchmarks, `rvr render --repeat`); whatever the frame held before, the image
  // is the same. Throws InputError for settings the renderer cannot honour.
  virtual void render_into(const Scene& scene, const RenderSettings& settings, Stats& stats,
                           Frame& frame) const = 0;
  // The same into a new frame.
  Frame render(const Scene& scene, const RenderSettings& settings, Stats& stats) const {
    Frame frame;
    render_into(scene, settings, stats, frame);
    return frame;
  }

  // Renders triangles as they stream by; `environment` supplies camera, lights, materials and
  // background (its mesh is ignored). Ray casters refuse: they need the whole scene.
  virtual bool can_stream() const { return false; }
  virtual Frame render_stream(const Scene& environment, TriangleStream& triangles,
                              const RenderSettings& settings, Stats& stats) const;

  // What it expects to hold for a render of this scene, in memory or streamed
  // (common/render/memory_estimate.h): at least what its ledger books. Default: the scene
  // geometry and the frame.
  virtual MemoryEstimate estimate_memory(const EstimatedScene& scene,
                                         const RenderSettings& settings) const;
};

}  // namespace rvr

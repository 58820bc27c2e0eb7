// SPDX-License-Identifier: Apache-2.0
#pragma once
// The Renderer interface every rasterizer shares: an in-memory mesh goes through in batches
// of Derived::kMeshBatchTriangles, a stream in the stream's batches, and both call the
// variant's one frame function,
//     Frame Derived::draw(context, settings, stats, mesh, storage, for_each_batch)
// where for_each_batch(fn) calls fn(const BatchView&) for each batch, in id order, `mesh` is
// the in-memory mesh (null when streaming) and `storage` a frame whose buffers the image
// reuses. Virtual calls once per frame; the batches and everything below are templates.
// Progress (RenderSettings::progress) counts the triangles of each batch once it is drawn.
#include <algorithm>
#include <cstddef>

#include "common/render/render_progress.h"
#include "common/render/renderer.h"
#include "raster/batch.h"
#include "raster/pipeline.h"

namespace rvr::raster {

template <class Derived>
class RasterRenderer : public Renderer {
 public:
  void render_into(const Scene& scene, const RenderSettings& settings, Stats& stats,
                   Frame& frame) const override {
    FrameContext context(scene, settings, *this, false);
    const size_t total = scene.mesh.triangle_count();
    begin_progress(settings.progress, ProgressUnit::Triangles, total);
    frame = derived().draw(context, settings, stats, &scene.mesh, std::move(frame), [&](auto&& fn) {
      for (size_t first = 0; first < total; first += Derived::kMeshBatchTriangles) {
        BatchView batch;  // a range of the mesh
        batch.mesh = &scene.mesh;
        batch.first = first;
        batch.count = std::min(Derived::kMeshBatchTriangles, total - first);
        fn(batch);
        count_progress(settings.progress, 0, batch.count);
      }
    });
  }

  bool can_stream() const override { return true; }

  Frame render_stream(const Scene& environment, TriangleStream& triangles,
                      const RenderSettings& settings, Stats& stats) const override {
    FrameContext context(environment, settings, *this, true);
    begin_progress(settings.progress, ProgressUnit::Triangles, triangles.size_hint());
    return derived().draw(context, settings, stats, nullptr, Frame{}, [&](auto&& fn) {
      for_each_stream_batch(triangles, stats, [&](const BatchView& batch) {
        fn(batch);
        count_progress(settings.progress, 0, batch.count);
      });
    });
  }

 private:
  const Derived& derived() const { return static_cast<const Derived&>(*this); }
};

}  // namespace rvr::raster

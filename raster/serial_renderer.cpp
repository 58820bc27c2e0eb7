// SPDX-License-Identifier: Apache-2.0
// The teaching renderers: the lecture's loop, one triangle at a time on one thread.
//   Build:  for each triangle: vertex stage, clip, project, snap, set up   (raster/setup.h)
//   Render: for each set-up triangle:
//             for each sample the traversal finds covered                  (raster/traverse_*.cpp)
//               interpolate, depth test, shade                             (raster/fragment.h)
// The two loops run a batch of triangles at a time, so that setup is timed as build in
// every raster variant (raster:tiled sets up and bins a batch before drawing it too).
#include <algorithm>
#include <string>
#include <vector>

#include "raster/raster_renderer.h"
#include "raster/render_targets.h"
#include "raster/renderers.h"
#include "raster/traverse.h"
#include "raster/wireframe.h"

namespace rvr::raster {

namespace {

std::string_view traversal_name(Traversal t) {
  switch (t) {
    case Traversal::Full: return "raster:full";
    case Traversal::BoundingBox: return "raster:bbox";
    default: return "raster:scanline";
  }
}

// The triangles of one batch, set up (Build), with the table their clipped pieces index.
struct SetUpBatch {
  std::vector<SetupTriangle> triangles;
  std::vector<ClipBarycentrics> clipped;
};

void set_up(const FrontEnd& front_end, const BatchView& batch, SetUpBatch& out,
            FrontEndCounters& counters) {
  out.triangles.clear();
  out.clipped.clear();
  SetupTriangle pieces[kMaxClipTriangles];
  ClipBarycentrics clipped[kMaxClipTriangles];
  for (size_t i = 0; i < batch.count; ++i) {
    glm::vec3 p[3];
    batch.positions(i, p);
    const int n =
        process_triangle(front_end, p, batch.id(i), uint32_t(i), pieces, clipped, counters);
    for (int k = 0; k < n; ++k) {
      out.triangles.emplace_back();
      keep_setup(pieces[k], clipped, out.triangles.back(), out.clipped);
    }
  }
}

// The set-up triangles a batch of `triangles` reserves: each one, and room for an eighth more
// from clipping (as raster:tiled's chunks reserve).
size_t reserved_setups(size_t triangles) { return triangles + triangles / 8; }

class SerialRenderer final : public RasterRenderer<SerialRenderer> {
 public:
  // Triangles set up before they are drawn: bounds the setups held whatever the mesh's size.
  static constexpr size_t kMeshBatchTriangles = kStreamBatchTriangles;

  explicit SerialRenderer(Traversal traversal) : traversal_(traversal) {}
  std::string_view name() const override { return traversal_name(traversal_); }
  const OptionTable& options() const override { return raster_options(); }

  MemoryEstimate estimate_memory(const EstimatedScene& scene,
                                 const RenderSettings& settings) const override {
    MemoryEstimate m = estimate_raster_memory(scene, settings);
    // One batch of setups, as draw() reserves them (the ledger books their capacity).
    m.scratch_bytes +=
        reserved_setups(batch_triangles(scene, kMeshBatchTriangles)) * sizeof(SetupTriangle);
    return m;
  }

  template <class ForEachBatch>
  Frame draw(const FrameContext& context, const RenderSettings& settings, Stats& stats,
             const TriangleMesh* mesh, Frame&& storage, ForEachBatch&& for_each_batch) const {
    RenderTargets buffers(context, settings, stats, std::move(storage));
    LineMask* lines = buffers.lines();
    FrontEndCounters front_counters;
    RasterCounters raster_counters;
    TeachingWriter writer(buffers.targets(), raster_counters);
    SetUpBatch setups;
    int64_t booked = 0;
    for_each_batch([&](const BatchView& batch) {
      {
        PhaseTimer timer(stats, Phase::Build);
        // Room for the whole batch and its clipped pieces at once (the first batch is the
        // largest): one allocation a frame, of the size estimate_memory counts.
        setups.triangles.reserve(reserved_setups(batch.count));
        set_up(context.front_end, batch, setups, front_counters);
        const int64_t bytes = int64_t(setups.triangles.capacity() * sizeof(SetupTriangle) +
                                      setups.clipped.capacity() * sizeof(ClipBarycentrics));
        stats.memory.add(MemoryCategory::Scratch, bytes - booked);
        booked = bytes;
      }
      {
        PhaseTimer timer(stats, Phase::Render);
        for (const SetupTriangle& triangle : setups.triangles) {
          writer.begin(triangle, batch, setups.clipped.data());
          traverse(traversal_, triangle, context.grid, writer);
        }
        writer.flush();
      }
      if (lines) lines->add_edges(context.front_end, settings.wireframe, batch);
    });
    stats.memory.release(MemoryCategory::Scratch, booked);
    return buffers.finish(context, settings, mesh, 1, front_counters, raster_counters, stats);
  }

 private:
  Traversal traversal_;
};

}  // namespace

std::unique_ptr<Renderer> make_serial_renderer(Traversal traversal) {
  return std::make_unique<SerialRenderer>(traversal);
}

MemoryEstimate estimate_raster_memory(const EstimatedScene& scene, const RenderSettings& settings) {
  // The scene geometry, and the frame, whose depth channel is the z-buffer.
  MemoryEstimate m = mesh_and_frame_estimate(scene, settings);
  // Beside the frame: the visibility buffer's barycentrics, and the wireframe's pixel mask.
  if (settings.deferred) m.framebuffer_bytes += render_samples(settings) * sizeof(glm::vec2);
  if (settings.wireframe != LineAlgorithm::None)
    m.framebuffer_bytes += uint64_t(settings.width) * uint64_t(settings.height) * sizeof(uint8_t);
  // A stream's batch of triangles, whatever the stream's length.
  if (scene.streamed) m.scratch_bytes += kStreamBatchBytes;
  return m;
}

uint64_t batch_triangles(const EstimatedScene& scene, size_t batch) {
  // a stream of unknown length may fill every batch
  if (scene.streamed && scene.size.triangles == 0) return batch;
  return std::min<uint64_t>(scene.size.triangles, batch);
}

}  // namespace rvr::raster

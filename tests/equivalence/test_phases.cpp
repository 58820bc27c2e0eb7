// SPDX-License-Identifier: Apache-2.0
// The README's phase definitions, for every renderer of ours: **build** is all the work
// before the first sample (a BVH or grid build; a rasterizer's vertex stage, clipping,
// triangle setup and binning; gl:llvmpipe's upload, compilation and warm-up draw), **render**
// the sample loop. What a test can hold without depending on the machine's speed: each phase
// is measured (build and render take some time, none is negative), and the phases are parts
// of the render call, so they add up to no more than its wall time. How build and render
// compare is for the benchmarks (bench_raster's build_ms and render_ms), not a test.
//
// The scene is many triangles all behind the camera, so that setting them up is real work
// (each is transformed and rejected, or put in an acceleration structure) while the sample
// loop has nothing to do: the figures printed show a renderer that timed its setup as render.
//
//            eye ->   (looking down -z)       soup of 50000 triangles at z > 0, behind it
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "app/cli/renderers.h"
#include "common/scene/generators.h"
#include "common/scene/scene_loader.h"
#include "common/scene/triangle_stream.h"
#include "common/util/clock.h"

namespace rvr {
namespace {

TEST(Phases, EveryRendererTimesItsSetupAndSampleLoopWithinTheCall) {
  Scene scene = load_scene("gen:soup?tris=50000&seed=3");
  // the soup fills the unit cube around the origin; the camera stands in front of it and
  // looks away from it
  scene.camera.eye = {0.0f, 0.0f, -4.0f};
  scene.camera.target = {0.0f, 0.0f, -10.0f};
  scene.camera.up = {0.0f, 1.0f, 0.0f};
  scene.camera.near = 0.1f;
  scene.camera.far = 100.0f;
  RenderSettings settings;
  settings.width = 8;
  settings.height = 8;
  settings.threads = 1;
  const RendererRegistry registry = all_renderers();
  for (const std::string& name : registry.names()) {
    SCOPED_TRACE(name);
    Stats stats;
    const int64_t start = monotonic_ns();
    registry.create(name)->render(scene, settings, stats);
    const double wall = double(monotonic_ns() - start) * 1e-9;
    const double build = stats.time(Phase::Build), render = stats.time(Phase::Render);
    std::printf("[ figures  ] %-16s build %8.3f ms  render %8.3f ms\n", name.c_str(), 1e3 * build,
                1e3 * render);
    EXPECT_GT(build, 0.0) << "every renderer sets the triangles up (brute: its list to test)";
    EXPECT_GT(render, 0.0);
    double phases = 0;
    for (int p = 0; p < kPhaseCount; ++p) {
      EXPECT_GE(stats.seconds[size_t(p)], 0.0) << to_string(Phase(p));
      phases += stats.seconds[size_t(p)];
    }
    // (a nanosecond a phase for the rounding of their seconds)
    EXPECT_LE(phases, wall + kPhaseCount * 1e-9) << "the phases are parts of the call";
  }
}

// A stream that takes its time producing each chunk, as a generator or an OBJ reader does.
class SlowStream final : public TriangleStream {
 public:
  explicit SlowStream(std::unique_ptr<TriangleStream> inner) : inner_(std::move(inner)) {}
  void for_each_chunk(size_t max_chunk, const ChunkConsumer& consume) override {
    inner_->for_each_chunk(
        max_chunk, [&](std::span<const Triangle> t, std::span<const uint32_t> i) {
          std::this_thread::sleep_for(std::chrono::milliseconds(kMillisecondsPerChunk));
          ++chunks;
          consume(t, i);
        });
  }
  static constexpr int kMillisecondsPerChunk = 20;
  int chunks = 0;

 private:
  std::unique_ptr<TriangleStream> inner_;
};

TEST(Phases, AStreamsProductionCountsAsLoadInEveryStreamingRenderer) {
  // The time a stream spends making its triangles is in no renderer's build or render: it is
  // the scene's loading, and the phases must hold it (else a streamed run's wall time is
  // far above its phases' sum).
  const std::string uri = "gen:sphere?tris=300000";
  const Scene environment = make_generator(uri)->environment();
  RenderSettings settings;
  settings.width = 8;
  settings.height = 8;
  const RendererRegistry registry = all_renderers();
  for (const std::string& name : registry.names()) {
    const auto renderer = registry.create(name);
    if (!renderer->can_stream()) continue;
    SCOPED_TRACE(name);
    SlowStream stream(stream_generator(make_generator(uri)));
    Stats stats;
    renderer->render_stream(environment, stream, settings, stats);
    ASSERT_GT(stream.chunks, 1);
    const double slept = 1e-3 * SlowStream::kMillisecondsPerChunk * stream.chunks;
    EXPECT_GE(stats.time(Phase::Load), slept);
  }
}

}  // namespace
}  // namespace rvr

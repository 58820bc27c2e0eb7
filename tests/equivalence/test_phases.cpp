// The README's phase definitions, for every renderer of ours (gl:llvmpipe, OpenGL, sets up
// triangles in its draw call): **build** is all the work before the
// first sample (a BVH or grid build; a rasterizer's vertex stage, clipping, triangle setup
// and binning), **render** the sample loop. The scene is many triangles all behind the
// camera: setting them up is real work (each is transformed and rejected, or put in an
// acceleration structure), while the sample loop has nothing to do (no triangle is left to
// traverse; every ray misses the structure's bounds). So a renderer that timed its setup
// as render would show a render phase far above its build.
//
//            eye ->   (looking down -z)       soup of 50000 triangles at z > 0, behind it
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <thread>

#include "app/cli/renderers.h"
#include "common/scene/generators.h"
#include "common/scene/scene_loader.h"
#include "common/scene/triangle_stream.h"

namespace rvr {
namespace {

TEST(Phases, TriangleSetupCountsAsBuildInEveryRenderer) {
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
    // The least of three renders' times per phase: a thread switched out during one
    // render's few-microsecond sample loop would otherwise make that loop look long.
    double build = 1e30, render = 1e30;
    for (int round = 0; round < 3; ++round) {
      Stats stats;
      registry.create(name)->render(scene, settings, stats);
      build = std::min(build, stats.time(Phase::Build));
      render = std::min(render, stats.time(Phase::Render));
    }
    std::printf("[ figures  ] %-16s build %8.3f ms  render %8.3f ms\n", name.c_str(), 1e3 * build,
                1e3 * render);
    if (name == "raycast:brute") {
      // the lecture's loop has no setup: every ray tests every triangle, all of it render
      EXPECT_GE(render, build);
      continue;
    }
    // OpenGL does its vertex stage and triangle setup inside glDrawArrays: gl:llvmpipe's
    // build is upload, compilation and a warm-up draw, its render clear + draw + glFinish
    // (gl/gl_frame.h), so its setup is render by the API's nature, not this contract's.
    if (name.starts_with("gl:")) continue;
    // Setup is in build. The margin is wide: render here is a loop over nothing (a few
    // microseconds) against thousands of triangles' setup.
    EXPECT_GT(build, 2.0 * render) << "build " << build << " s, render " << render << " s";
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

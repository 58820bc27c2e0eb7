// SPDX-License-Identifier: Apache-2.0
// raster/ benchmarks, shaped like Embree's tutorials/common/benchmark_render.h: scenes are
// loaded once outside the timed loop, one warm-up render, then `for (auto _ : state)`;
// rates are benchmark::Counter(..., kIsRate).
//
//   Render/<variant>/<scene>/<size>/threads:<n>   Mtris/s (triangles in) and Mpixels/s;
//                                                 tiled-store and tiled-depth are raster:tiled's
//                                                 frame with the fragments stored white, or
//                                                 only depth-tested (raster/tiled/frame_work.h)
//   Plane/<variant>/<mode>/threads:<n>            the full-screen plane (every
//                                                 sample shaded once) in each shading mode
//   memset/threads:<n>, frame_clear/threads:<n>   a frame's bytes written by memset and by its
//                                                 clear (bench/common/frame_benches.h)
//   Fillrate/<size>px/threads:<n>                 the fill-rate sweep, shaped like Intel Masked
//                                                 Occlusion Culling's FillrateTest: random
//                                                 right triangles with legs of <size> pixels
//   StreamRss/<mode>/tris:<n>                     peak RSS of a child `rvr render [--stream]`
//                                                 at 1920x1080 spp 1 (fork/exec; the child's own
//                                                 VmHWM, from its --stats)
//
// CPU time is the process's (all threads): on a machine shared with other work, wall-clock
// speed-ups understate what the threads do; CPU per frame shows the parallel overhead.
// Run: build/bench/raster/bench_raster --benchmark_format=json > raster.json
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "bench/common/frame_benches.h"
#include "bench/common/timed.h"
#include "common/scene/scene_loader.h"
#include "common/shading/shading.h"
#include "common/util/keep_heap.h"
#include "raster/renderers.h"
#include "raster/tiled/frame_work.h"

namespace rvr::raster {
namespace {

const char* const kBunny = "/usr/share/glmark2/models/bunny.obj";
const char* const kSphere = "gen:sphere?tris=1000000";
const char* const kPlane = "plane";  // bench/common/frame_benches.h

const Scene& cached_scene(const std::string& source) {
  static std::map<std::string, std::unique_ptr<Scene>> scenes;
  auto& slot = scenes[source];
  if (!slot)
    slot = std::make_unique<Scene>(source == kPlane ? rvr::bench::full_screen_plane()
                                                    : load_scene(source));
  return *slot;
}

std::unique_ptr<Renderer> make(const std::string& variant) {
  if (variant == "full") return make_serial_renderer(Traversal::Full);
  if (variant == "bbox") return make_serial_renderer(Traversal::BoundingBox);
  if (variant == "scanline") return make_serial_renderer(Traversal::Scanline);
  if (variant == "tiled-store") return make_tiled_renderer_doing(TiledWork::Store);
  if (variant == "tiled-depth") return make_tiled_renderer_doing(TiledWork::DepthOnly);
  return make_tiled_renderer();
}

void run_render(benchmark::State& state, const Renderer& renderer, const Scene& scene,
                const RenderSettings& settings) {
  // Frame after frame into one Frame, as llvmpipe and Embree's viewers keep their framebuffer.
  Frame frame;
  {
    Stats warm_up;
    renderer.render_into(scene, settings, warm_up, frame);
  }
  uint64_t covered = 0;
  double build = 0, render = 0, shade = 0;
  for (auto _ : state) {
    Stats stats;
    renderer.render_into(scene, settings, stats, frame);
    benchmark::DoNotOptimize(frame.color.data());
    covered = stats.count(counter::kSamplesCovered);
    build = stats.time(Phase::Build);
    render = stats.time(Phase::Render);
    shade = stats.time(Phase::Shade);
  }
  const double iterations = double(state.iterations());
  state.counters["Mtris/s"] = benchmark::Counter(
      double(scene.mesh.triangle_count()) * iterations / 1e6, benchmark::Counter::kIsRate);
  state.counters["Mpixels/s"] = benchmark::Counter(
      double(settings.width) * settings.height * iterations / 1e6, benchmark::Counter::kIsRate);
  state.counters["covered"] = double(covered);
  state.counters["build_ms"] = build * 1e3;
  state.counters["render_ms"] = render * 1e3;
  state.counters["shade_ms"] = shade * 1e3;
}

// spans: raster:tiled's option (raster/pipeline.h), or empty for its default.
void bench_variant(benchmark::State& state, const std::string& variant, const std::string& source,
                   int width, int height, int threads, bool deferred, const std::string& spans,
                   ShadingMode shading) {
  const Scene& scene = cached_scene(source);
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.threads = threads;
  settings.shading = shading;
  settings.deferred = deferred;
  if (!spans.empty()) settings.options["spans"] = spans;
  const auto renderer = make(variant);
  run_render(state, *renderer, scene, settings);
}

// Random right triangles with legs of `size` pixels, at random positions and depths, facing
// the camera (Masked Occlusion Culling's FillrateTest draws such triangles).
Scene fillrate_scene(int size, int width, int height, size_t count) {
  Scene scene;
  scene.camera.eye = {0, 0, 0};
  scene.camera.target = {0, 0, -1};
  scene.camera.near = 0.1f;
  scene.camera.far = 100.0f;
  scene.camera.width = width;
  scene.camera.height = height;
  const Camera camera(scene.camera);
  std::mt19937 rng{uint32_t(size)};
  std::uniform_real_distribution<float> ux(0.0f, float(width - size)),
      uy(0.0f, float(height - size)), depth(1.0f, 50.0f);
  for (size_t i = 0; i < count; ++i) {
    const glm::vec2 o{ux(rng), uy(rng)};
    const float d = depth(rng);
    const glm::vec2 corners[3] = {o, o + glm::vec2(float(size), 0.0f),
                                  o + glm::vec2(0.0f, float(size))};
    for (const glm::vec2 c : corners) {
      const Ray ray = camera.ray_through(c);
      scene.mesh.positions.push_back(ray.origin + d * ray.direction);  // depth d exactly
      scene.mesh.normals.emplace_back(0, 0, 1);
    }
    const uint32_t b = uint32_t(3 * i);
    scene.mesh.indices.emplace_back(b, b + 1, b + 2);
    scene.mesh.materials.push_back(0);
  }
  return scene;
}

void bench_fillrate(benchmark::State& state, int size, int threads, const std::string& spans) {
  const int width = 1920, height = 1080;
  const double area = 0.5 * size * size;
  const size_t count = size_t(std::clamp(40e6 / area, 2000.0, 400000.0));
  const Scene scene = fillrate_scene(size, width, height, count);
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.threads = threads;
  settings.shading = ShadingMode::TriangleId;  // cheap shading: the raster's own fill rate
  if (!spans.empty()) settings.options["spans"] = spans;
  const auto renderer = make_tiled_renderer();
  Frame frame;
  {
    Stats warm_up;
    renderer->render_into(scene, settings, warm_up, frame);
  }
  uint64_t covered = 0;
  for (auto _ : state) {
    Stats stats;
    renderer->render_into(scene, settings, stats, frame);
    benchmark::DoNotOptimize(frame.color.data());
    covered = stats.count(counter::kSamplesCovered);
  }
  const double iterations = double(state.iterations());
  state.counters["Mtris/s"] =
      benchmark::Counter(double(count) * iterations / 1e6, benchmark::Counter::kIsRate);
  state.counters["Mpixels/s"] =
      benchmark::Counter(double(covered) * iterations / 1e6, benchmark::Counter::kIsRate);
  state.counters["triangles"] = double(count);
}

// Peak RSS (MiB) of `rvr render SOURCE --renderer raster:tiled [--stream] ...` run as a child,
// as the child reports it (--stats: process_peak_rss_bytes, its VmHWM). Not wait4's
// ru_maxrss: Linux carries the pre-exec high-water mark into it, so a child forked from this
// process, which by then holds the Render cases' scenes, would read this process's size.
double child_peak_rss_mib(const std::string& source, bool stream, const char* size = "1920x1080") {
  const std::string rvr = std::string(RVR_BINARY_DIR) + "/rvr";
  const std::filesystem::path temp = std::filesystem::temp_directory_path();
  const std::string out = temp / "rvr_bench_stream.png";
  const std::string stats = temp / ("rvr_bench_stream_" + std::to_string(getpid()) + ".json");
  std::vector<std::string> args = {rvr,       "render",    source,  "--renderer", "raster:tiled",
                                   "--size",  size,        "--spp", "1",          "--threads",
                                   "2",       "--shading", "flat",  "--out",      out,
                                   "--stats", stats};
  if (stream) args.emplace_back("--stream");
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (!freopen("/dev/null", "w", stdout)) _exit(126);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  const bool ran =
      pid >= 0 && waitpid(pid, &status, 0) == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  nlohmann::json report;
  if (ran) {
    std::ifstream in(stats);
    report = nlohmann::json::parse(in, nullptr, false);
  }
  std::error_code ignored;
  std::filesystem::remove(stats, ignored);
  if (!ran || report.is_discarded() || !report.contains("process_peak_rss_bytes")) return -1.0;
  const double bytes = report["process_peak_rss_bytes"].get<double>();
  return bytes < 0.0 ? -1.0 : bytes / (1024.0 * 1024.0);
}

void bench_stream_rss(benchmark::State& state, bool stream) {
  const int64_t tris = state.range(0);
  const std::string source = "gen:sphere?tris=" + std::to_string(tris);
  double rss = 0.0;
  for (auto _ : state) rss = child_peak_rss_mib(source, stream);
  if (rss < 0.0) {
    state.SkipWithError(
        "rvr render failed, or wrote no process_peak_rss_bytes (is build/rvr built?)");
    return;
  }
  // The process without a frame or a mesh: shared libraries, TBB, the runtime.
  static const double baseline = child_peak_rss_mib("gen:stack?layers=1", false, "16x16");
  if (baseline < 0.0) {
    state.SkipWithError("the baseline rvr render (16x16) failed");
    return;
  }
  state.counters["peak_rss_MiB"] = rss;
  state.counters["above_baseline_MiB"] = rss - baseline;
  // colour, depth (= the z-buffer), id: 20 bytes per sample
  state.counters["framebuffers_MiB"] = 1920.0 * 1080.0 * 20.0 / (1024.0 * 1024.0);
}

}  // namespace
}  // namespace rvr::raster

int main(int argc, char** argv) {
  using namespace rvr::raster;
  using rvr::ShadingMode;
  using rvr::bench::timed_in_ms;
  rvr::keep_freed_memory_in_heap();
  benchmark::Initialize(&argc, argv);
  struct Case {
    const char* scene_name;
    const char* source;
  };
  const Case scenes[] = {{"bunny", kBunny}, {"sphere1M", kSphere}};
  for (const Case& c : scenes) {
    const std::string base = std::string("/") + c.scene_name;
    // raster:full is quadratic (every screen sample per triangle): a small image only
    benchmark::RegisterBenchmark(("Render/full" + base + "/96x54/threads:1").c_str(), bench_variant,
                                 "full", c.source, 96, 54, 1, false, "", ShadingMode::Phong)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);
    for (const char* v : {"bbox", "scanline"})
      timed_in_ms(benchmark::RegisterBenchmark(
          (std::string("Render/") + v + base + "/1920x1080/threads:1").c_str(), bench_variant, v,
          c.source, 1920, 1080, 1, false, "", ShadingMode::Phong));
    for (int threads : {1, 2}) {
      timed_in_ms(benchmark::RegisterBenchmark(
          ("Render/tiled" + base + "/1920x1080/threads:" + std::to_string(threads)).c_str(),
          bench_variant, "tiled", c.source, 1920, 1080, threads, false, "", ShadingMode::Phong));
      timed_in_ms(benchmark::RegisterBenchmark(
          ("Render/tiled-descent" + base + "/1920x1080/threads:" + std::to_string(threads)).c_str(),
          bench_variant, "tiled", c.source, 1920, 1080, threads, false, "0", ShadingMode::Phong));
      timed_in_ms(benchmark::RegisterBenchmark(
          ("Render/tiled-deferred" + base + "/1920x1080/threads:" + std::to_string(threads))
              .c_str(),
          bench_variant, "tiled", c.source, 1920, 1080, threads, true, "", ShadingMode::Phong));
      for (const char* v : {"tiled-store", "tiled-depth"})
        timed_in_ms(benchmark::RegisterBenchmark(
            (std::string("Render/") + v + base + "/1920x1080/threads:" + std::to_string(threads))
                .c_str(),
            bench_variant, v, c.source, 1920, 1080, threads, false, "", ShadingMode::Phong));
    }
  }
  for (int threads : {1, 2}) {
    const std::string suffix = "/threads:" + std::to_string(threads);
    for (const ShadingMode mode :
         {ShadingMode::Phong, ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Normal,
          ShadingMode::Depth, ShadingMode::TriangleId, ShadingMode::Barycentric})
      timed_in_ms(benchmark::RegisterBenchmark(
                      ("Plane/tiled/" + std::string(rvr::to_string(mode)) + suffix).c_str(),
                      bench_variant, "tiled", kPlane, 1920, 1080, threads, false, "", mode),
                  0.5);
    for (const char* v : {"tiled-store", "tiled-depth"})
      timed_in_ms(benchmark::RegisterBenchmark((std::string("Plane/") + v + suffix).c_str(),
                                               bench_variant, v, kPlane, 1920, 1080, threads, false,
                                               "", ShadingMode::Phong),
                  0.5);
  }
  rvr::bench::register_frame_write_benchmarks();
  for (int size : {10, 25, 50, 100, 250, 500})
    for (int threads : {1, 2})
      timed_in_ms(benchmark::RegisterBenchmark(
          ("Fillrate/" + std::to_string(size) + "px/threads:" + std::to_string(threads)).c_str(),
          bench_fillrate, size, threads, ""));
  for (int size : {10, 25, 50, 100, 250, 500})
    timed_in_ms(benchmark::RegisterBenchmark(
        ("Fillrate-descent/" + std::to_string(size) + "px/threads:1").c_str(), bench_fillrate, size,
        1, "0"));
  for (const bool stream : {true, false})
    benchmark::RegisterBenchmark(stream ? "StreamRss/stream" : "StreamRss/in-memory",
                                 bench_stream_rss, stream)
        ->Arg(100000)
        ->Arg(1000000)
        ->Arg(10000000)
        ->Iterations(1)
        ->Unit(benchmark::kSecond)
        ->UseRealTime();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

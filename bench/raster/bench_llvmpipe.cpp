// SPDX-License-Identifier: Apache-2.0
// Mesa's llvmpipe, through the gl:llvmpipe renderer (gl/), on the scenes and camera of
// bench_raster, so that raster:tiled's frame time can be read as a ratio against a production
// software rasterizer measured on the same machine in the same session
// (bench/raster/compare_llvmpipe.sh).
//
//   llvmpipe/<scene>/1920x1080/threads:<n>   one whole frame: gl:llvmpipe's render phase,
//                                            glClear of its attachments, glDrawArrays,
//                                            glFinish; ms per frame, Mtris/s and Mpixels/s,
//                                            "covered" pixels
//   llvmpipe_app/<scene>/1920x1080/threads:<n>  the same image drawn as an application draws
//                                            for speed (gl/app_frame.h: vertex arrays,
//                                            glDrawElements, RGBA8 colour, 24-bit depth):
//                                            llvmpipe at its best, the report's peer
//
// The same work as gl:llvmpipe's `rvr render` (gl/gl_frame.h), the build phase (upload,
// compile, framebuffers, warm-up draw) done once outside the timing, as bench_raster's
// Render/tiled draws into one kept Frame: Camera::clip_from_world(), 1 sample per pixel,
// Phong by common/shading/shading.h's contract in GLSL, colour (RGBA32F), triangle id (R32UI) and
// view depth (R32F) per sample and a 32-bit float depth test, as raster:tiled keeps float RGB,
// depth and id per sample.
//
// Threads: llvmpipe reads LP_NUM_THREADS once, when the first context creates its screen, so
// one process benchmarks one thread count: `--threads N` sets LP_NUM_THREADS=N before that
// (otherwise the environment's value, or the core count, is used and named). llvmpipe's
// vertex processing and binning run on the calling thread, its rasterisation and fragment
// shading on the N worker threads; CPU time is the process's, as in bench_raster.
//
//   build/bench/raster/bench_llvmpipe --threads 2
//   build/bench/raster/bench_llvmpipe --write-png /tmp/llvmpipe_bunny.png bunny
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "common/frame/frame_files.h"
#include "common/render/renderer.h"
#include "common/scene/scene_loader.h"
#include "common/util/keep_heap.h"
#include "gl/app_frame.h"
#include "gl/context.h"
#include "gl/gl_frame.h"
#include "raster/renderers.h"

namespace rvr::bench_llvmpipe {
namespace {

const char* const kBunny = "/usr/share/glmark2/models/bunny.obj";
const char* const kSphere = "gen:sphere?tris=1000000";
const char* const kSphere4M = "gen:sphere?tris=4000000";
constexpr int kWidth = 1920, kHeight = 1080;

std::string scene_source(const std::string& name) {
  if (name == "bunny") return kBunny;
  if (name == "sphere1M") return kSphere;
  if (name == "sphere4M") return kSphere4M;
  return name;  // any scene rvr loads
}

// The settings bench_raster's Render/tiled cases use.
RenderSettings settings_for(int threads) {
  RenderSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  settings.threads = threads;
  settings.shading = ShadingMode::Phong;
  return settings;
}

int lp_threads() {
  const char* value = std::getenv("LP_NUM_THREADS");
  return value ? std::atoi(value) : 0;
}

// The scenes and their GL side, built once each, while the process holds the context.
struct Session {
  explicit Session(int threads) : lock(threads) {}
  gl::ContextLock lock;
  std::map<std::string, std::unique_ptr<Scene>> scenes;
  std::map<std::string, Stats> stats;
  std::map<std::string, std::unique_ptr<gl::GlFrame>> frames;  // destroyed before the lock
  std::map<std::string, std::unique_ptr<gl::AppFrame>> app_frames;

  const Scene& scene(const std::string& source) {
    auto& slot = scenes[source];
    if (!slot) slot = std::make_unique<Scene>(load_scene(source));
    return *slot;
  }
  gl::GlFrame& frame(const std::string& source) {
    auto& slot = frames[source];
    if (!slot)
      slot = std::make_unique<gl::GlFrame>(lock, scene(source), settings_for(lp_threads()),
                                           stats[source]);
    return *slot;
  }
  gl::AppFrame& app_frame(const std::string& source) {
    auto& slot = app_frames[source];
    if (!slot)
      slot = std::make_unique<gl::AppFrame>(lock, scene(source), settings_for(lp_threads()),
                                            stats[source + " app"]);
    return *slot;
  }
  ~Session() {
    frames.clear();
    app_frames.clear();
  }
};

// Triangles and pixels per second over the benchmark's iterations, for either frame.
void set_rates(benchmark::State& state, size_t triangles) {
  const double iterations = double(state.iterations());
  state.counters["Mtris/s"] =
      benchmark::Counter(double(triangles) * iterations / 1e6, benchmark::Counter::kIsRate);
  state.counters["Mpixels/s"] =
      benchmark::Counter(double(kWidth) * kHeight * iterations / 1e6, benchmark::Counter::kIsRate);
}

// The application draw (gl/app_frame.h): what an application drawing for speed gets from
// llvmpipe, the report's peer.
void bench_app_frame(benchmark::State& state, Session* session, const std::string& source) {
  try {
    gl::AppFrame& g = session->app_frame(source);
    for (auto _ : state) g.draw();
    set_rates(state, g.triangles_drawn());
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
  }
}

uint64_t covered_pixels(const Frame& frame) {
  uint64_t covered = 0;
  for (uint32_t id : frame.triangle) covered += id != kNoTriangle;  // spp 1: one per pixel
  return covered;
}

void bench_frame(benchmark::State& state, Session* session, const std::string& source) {
  try {
    gl::GlFrame& g = session->frame(source);
    g.draw();
    Frame frame;
    g.read(frame);
    const uint64_t covered = covered_pixels(frame);
    for (auto _ : state) g.draw();
    set_rates(state, g.triangles_drawn());
    state.counters["covered"] = double(covered);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
  }
}

// --write-png FILE SCENE: llvmpipe's frame as an sRGB PNG (row 0 at the top, like `rvr render`),
// and the pixel coverage of llvmpipe and raster:tiled side by side.
int write_png(Session& session, const std::string& path, const std::string& scene_name) {
  const std::string source = scene_source(scene_name);
  gl::GlFrame& g = session.frame(source);
  g.draw();
  Frame theirs;
  g.read(theirs);
  Image image;
  image.width = kWidth;
  image.height = kHeight;
  image.pixels = theirs.resolve();
  write_image(path, image);

  // Ours, same camera and size, for the coverage and a colour difference.
  Stats stats;
  const Frame ours =
      raster::make_tiled_renderer()->render(session.scene(source), settings_for(2), stats);
  uint64_t both = 0, differ = 0;
  double abs_sum = 0;
  for (size_t i = 0; i < ours.sample_count(); ++i) {
    const bool a = ours.triangle[i] != kNoTriangle, b = theirs.triangle[i] != kNoTriangle;
    if (a != b) ++differ;
    if (a && b) {
      ++both;
      for (int k = 0; k < 3; ++k)
        abs_sum += std::abs(int(linear_to_srgb8(ours.color[i][k])) -
                            int(linear_to_srgb8(theirs.color[i][k])));
    }
  }
  std::printf("%s (%s, %s)\n", path.c_str(), session.lock.info().renderer.c_str(),
              session.lock.info().version.c_str());
  std::printf(
      "covered pixels: llvmpipe %llu, raster:tiled %llu, coverage differs on %llu; "
      "mean |difference| over pixels both cover %.3f of 255 (8-bit sRGB)\n",
      (unsigned long long)covered_pixels(theirs), (unsigned long long)covered_pixels(ours),
      (unsigned long long)differ, both ? abs_sum / (3.0 * double(both)) : 0.0);
  return 0;
}

}  // namespace
}  // namespace rvr::bench_llvmpipe

int main(int argc, char** argv) {
  using namespace rvr::bench_llvmpipe;
  rvr::keep_freed_memory_in_heap();
  // Our own options first; what is left goes to Google Benchmark.
  std::string png_path, png_scene;
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--threads" && i + 1 < argc) {
      setenv("LP_NUM_THREADS", argv[++i], 1);
    } else if (a == "--write-png" && i + 2 < argc) {
      png_path = argv[++i];
      png_scene = argv[++i];
    } else if (a == "--help" || a == "-h") {
      std::printf(
          "usage: %s [--threads N] [benchmark options]\n"
          "       %s [--threads N] --write-png FILE SCENE   (SCENE: bunny, sphere1M or a scene "
          "source)\n"
          "--threads N sets LP_NUM_THREADS (llvmpipe's rasteriser threads) for this process.\n",
          argv[0], argv[0]);
      return 0;
    } else {
      rest.push_back(argv[i]);
    }
  }
  setenv("GALLIUM_DRIVER", "llvmpipe", 0);
  if (std::string(std::getenv("GALLIUM_DRIVER")) != "llvmpipe")
    std::fprintf(stderr, "warning: GALLIUM_DRIVER=%s, not llvmpipe\n",
                 std::getenv("GALLIUM_DRIVER"));
  if (!std::getenv("LP_NUM_THREADS"))  // llvmpipe's default: one per core; name it
    setenv("LP_NUM_THREADS", std::to_string(std::thread::hardware_concurrency()).c_str(), 1);
  const int threads = lp_threads();

  std::unique_ptr<Session> session;
  try {
    session = std::make_unique<Session>(threads);
    if (!png_path.empty()) return write_png(*session, png_path, png_scene);
    benchmark::AddCustomContext("gl_renderer", session->lock.info().renderer);
    benchmark::AddCustomContext("gl_version", session->lock.info().version);
    benchmark::AddCustomContext("LP_NUM_THREADS", std::to_string(threads));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_llvmpipe: %s\n", e.what());
    return 1;
  }

  int rest_argc = int(rest.size());
  benchmark::Initialize(&rest_argc, rest.data());
  if (benchmark::ReportUnrecognizedArguments(rest_argc, rest.data())) return 2;
  const std::string suffix = "/1920x1080/threads:" + std::to_string(threads);
  for (const auto& [name, source] : {std::pair{"bunny", kBunny}, std::pair{"sphere1M", kSphere},
                                     std::pair{"sphere4M", kSphere4M}}) {
    benchmark::RegisterBenchmark(("llvmpipe/" + std::string(name) + suffix).c_str(), bench_frame,
                                 session.get(), std::string(source))
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MeasureProcessCPUTime();
    benchmark::RegisterBenchmark(("llvmpipe_app/" + std::string(name) + suffix).c_str(),
                                 bench_app_frame, session.get(), std::string(source))
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MeasureProcessCPUTime();
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

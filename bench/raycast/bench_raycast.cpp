// SPDX-License-Identifier: Apache-2.0
// Ray casting benchmarks, shaped like Embree's benchmark_render.h: scene
// load and acceleration-structure build outside the timed loop, one warm-up frame, then
// `for (auto _ : state)` over whole frames; rates as benchmark::Counter(..., kIsRate) over
// wall-clock time; the CPU column is the whole process's (all threads).
//
//   embree/SCENE/MODE/threads:N       full frame: camera rays, Phong under the headlight, store
//   embree_store/SCENE/MODE/threads:N the full frame's stores (depth, id, tile images copied
//                                     out) with every hit white: no fetch, no shading
//   embree_bare/SCENE/MODE/threads:N  the same rays through the same calls, nothing shaded
//                                     or stored; so bare -> store is what writing the frame
//                                     costs, store -> embree what shading costs
//   embree_plane/SHADING/threads:N    the full-screen plane (every sample shaded
//                                     once) in each shading mode, packets of the native width;
//                                     embree_store/plane and embree_bare/plane beside it
//   memset/threads:N, frame_clear/threads:N  a frame's bytes written by memset and by a clear
//                                     (bench/common/frame_benches.h)
//   embree_build/SCENE/QUALITY        the BVH build alone (2 threads)
//   embree_quality/SCENE/QUALITY      full frames (packet16, 1 thread) over each build quality
//   shade_only/SCENE                  shade() alone over one frame's hits (1 thread)
//   fetch_and_shade/SCENE             TriangleMesh::triangle() + shade() over the same hits
//   shade_batch/SCENE                 the same hits through ShadeBatch (fetch included): SIMD lanes
//   grid/SCENE/threads:N              raycast:grid's frame (grid built outside the loop)
//   brute/SCENE/threads:N             raycast:brute at a small size
//
// SCENE is the bunny (/usr/share/glmark2/models/bunny.obj, its automatic camera) and a
// 1M-triangle sphere (gen:sphere?tris=1000000, the generator's camera), 1920x1080, spp 1;
// embree*/sphere4m/MODE the 4M sphere for the report's peers, at the native packet width
// and at 16.
//
// Extra commands, for the comparison with Embree's viewer_stream (compare_viewer_stream.sh):
//   bench_raycast --print-viewer-args SCENE    the viewer's --vp/--vi/--vu/--fov for our camera
//   bench_raycast --write-obj SCENE FILE       the scene's mesh as an OBJ file
//   bench_raycast --print-native-mode          the packet mode raycast:embree's default takes
//                                              here (packet8 on AVX2, packet16 on AVX-512)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include "bench/common/frame_benches.h"
#include "bench/common/timed.h"
#include "common/render/culling.h"
#include "common/render/renderer.h"
#include "common/scene/scene_loader.h"
#include "common/shading/shade_batch.h"
#include "common/util/keep_heap.h"
#include "raycast/brute.h"
#include "raycast/cast_frame.h"
#include "raycast/embree/embree_renderer.h"
#include "raycast/embree/embree_scene.h"
#include "raycast/grid.h"

namespace {

using namespace rvr;
using namespace rvr::raycast;
using rvr::bench::timed_in_ms;

const char* const kBunny = "/usr/share/glmark2/models/bunny.obj";
const char* const kSphere = "gen:sphere?tris=1000000";

const char* const kSphere4M = "gen:sphere?tris=4000000";  // the peers' third scene only
std::string scene_source(std::string_view name) {
  if (name == "bunny") return kBunny;
  return name == "sphere4m" ? kSphere4M : kSphere;
}
Scene load_scene_named(std::string_view name) {
  return name == "plane" ? rvr::bench::full_screen_plane() : load_scene(scene_source(name));
}

// Scenes are loaded once per process and kept.
const Scene& scene_named(std::string_view name) {
  static std::map<std::string, std::unique_ptr<Scene>, std::less<>> cache;
  auto it = cache.find(name);
  if (it == cache.end())
    it = cache.emplace(std::string(name), std::make_unique<Scene>(load_scene_named(name))).first;
  return *it->second;
}

RenderSettings frame_settings(int width, int height, int threads,
                              ShadingMode shading = ShadingMode::Phong) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.spp = 1;
  s.threads = threads;
  s.shading = shading;
  return s;
}

void set_rate_counters(benchmark::State& state, uint64_t rays_per_frame) {
  state.counters["Mrays/s"] = benchmark::Counter(
      double(rays_per_frame) * double(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
  state.counters["rays"] = double(rays_per_frame);
}

// The Embree scene of a scene name, built once (2 threads) and kept; medium quality unless
// asked (the renderer's default).
const EmbreeScene& embree_scene_named(std::string_view name, RTCBuildQuality quality) {
  static std::map<std::pair<std::string, int>, std::unique_ptr<EmbreeScene>> cache;
  const auto key = std::make_pair(std::string(name), int(quality));
  auto it = cache.find(key);
  if (it == cache.end()) {
    const Scene& scene = scene_named(name);
    const auto triangles = kept_triangles(scene.mesh, scene.camera.eye, false);
    it =
        cache
            .emplace(key, std::make_unique<EmbreeScene>(scene.mesh, triangles, quality, 2, nullptr))
            .first;
  }
  return *it->second;
}

// shaded: the renderer's frame (render_embree_frame); else its stores alone, every hit white
// (store_embree_frame).
void bm_embree_frame(benchmark::State& state, const std::string& scene_name, EmbreeMode mode,
                     int threads, RTCBuildQuality quality, bool shaded, ShadingMode shading) {
  const Scene& scene = scene_named(scene_name);
  const RenderSettings settings = frame_settings(1920, 1080, threads, shading);
  const EmbreeFrameJob job(embree_scene_named(scene_name, quality), scene, settings, mode);
  Frame frame =
      Frame::allocate(settings.width, settings.height, 1, job.shading.background, false, nullptr);
  Stats stats;
  auto draw = [&] {
    shaded ? render_embree_frame(job, frame, stats) : store_embree_frame(job, frame);
  };
  draw();  // warm-up
  for (auto _ : state) {
    draw();
    benchmark::DoNotOptimize(frame.color.data());
    benchmark::ClobberMemory();
  }
  set_rate_counters(state, frame.sample_count());
}

void bm_embree_bare(benchmark::State& state, const std::string& scene_name, EmbreeMode mode,
                    int threads) {
  const Scene& scene = scene_named(scene_name);
  const RenderSettings settings = frame_settings(1920, 1080, threads);
  const EmbreeFrameJob job(embree_scene_named(scene_name, RTC_BUILD_QUALITY_MEDIUM), scene,
                           settings, mode);
  uint64_t hits = trace_embree_frame(job);  // warm-up
  for (auto _ : state) {
    hits = trace_embree_frame(job);
    benchmark::DoNotOptimize(hits);
  }
  state.counters["hits"] = double(hits);
  set_rate_counters(state, uint64_t(settings.width) * uint64_t(settings.height));
}

void bm_embree_build(benchmark::State& state, const std::string& scene_name,
                     RTCBuildQuality quality) {
  const Scene& scene = scene_named(scene_name);
  const auto triangles = kept_triangles(scene.mesh, scene.camera.eye, false);
  MemoryLedger ledger;
  for (auto _ : state) {
    EmbreeScene accel(scene.mesh, triangles, quality, 2, &ledger);
    benchmark::DoNotOptimize(accel.handle());
  }
  state.counters["Mtris/s"] = benchmark::Counter(
      double(triangles.size()) * double(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
  state.counters["bvh_MiB"] =
      double(ledger.peak(MemoryCategory::AccelerationStructure)) / (1 << 20);
}

// Where the shading share of a frame goes: shade() alone on pre-fetched triangles, the
// attribute fetch (TriangleMesh::triangle) plus shade(), and ShadeBatch (fetch included), over
// the hits of one frame, in frame order. (Barycentrics are not kept by a Frame; every hit is
// shaded at its triangle's centre.)
enum class ShadePath { Prefetched, FetchAndShade, Batch };

void bm_shade(benchmark::State& state, const std::string& scene_name, ShadePath path) {
  const Scene& scene = scene_named(scene_name);
  const RenderSettings settings = frame_settings(1920, 1080, 2);
  const EmbreeFrameJob job(embree_scene_named(scene_name, RTC_BUILD_QUALITY_MEDIUM), scene,
                           settings, EmbreeMode::Packet16);
  Frame frame =
      Frame::allocate(settings.width, settings.height, 1, job.shading.background, false, nullptr);
  Stats stats;
  render_embree_frame(job, frame, stats);
  std::vector<Hit> hits;
  std::vector<Triangle> triangles;
  for (size_t i = 0; i < frame.sample_count(); ++i)
    if (frame.triangle[i] != kNoTriangle) {
      hits.push_back(Hit{frame.triangle[i], 1.0f / 3.0f, 1.0f / 3.0f, frame.depth[i]});
      if (path == ShadePath::Prefetched)
        triangles.push_back(scene.mesh.triangle(frame.triangle[i]));
    }
  glm::vec3 sum(0.0f);
  ShadeBatch batch(job.shading);
  glm::vec3 colors[kShadeLanes];
  for (auto _ : state) {
    switch (path) {
      case ShadePath::Prefetched:
        for (size_t i = 0; i < hits.size(); ++i) sum += shade(job.shading, triangles[i], hits[i]);
        break;
      case ShadePath::FetchAndShade:
        for (const Hit& hit : hits)
          sum += shade(job.shading, scene.mesh.triangle(hit.triangle), hit);
        break;
      case ShadePath::Batch:
        for (size_t first = 0; first < hits.size(); first += kShadeLanes) {
          const size_t n = std::min(hits.size() - first, size_t(kShadeLanes));
          for (size_t k = 0; k < n; ++k) batch.add(scene.mesh, hits[first + k]);
          batch.shade(colors);
          for (size_t k = 0; k < n; ++k) sum += colors[k];
        }
        break;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["ns/hit"] =
      benchmark::Counter(double(hits.size()) * double(state.iterations()) * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["hits"] = double(hits.size());
}

template <class Tracer>
void run_cast_frames(benchmark::State& state, const Scene& scene, const RenderSettings& settings,
                     const Tracer& tracer) {
  const Camera camera = make_camera(scene, settings);
  Stats stats;
  uint64_t rays = 0;
  Frame frame;
  for (auto _ : state) {
    Stats frame_stats;
    cast_frame(scene, camera, settings, tracer, frame_stats, true, frame);
    benchmark::DoNotOptimize(frame.color.data());
    rays = frame_stats.count(counter::kRays);
    state.counters["tests/ray"] =
        double(frame_stats.count(counter::kRayTriangleTests)) / double(rays);
    state.counters["cells/ray"] =
        double(frame_stats.count(counter::kGridCellsVisited)) / double(rays);
  }
  set_rate_counters(state, rays);
}

void bm_grid(benchmark::State& state, const std::string& scene_name, int width, int height,
             int threads) {
  const Scene& scene = scene_named(scene_name);
  const auto triangles = kept_triangles(scene.mesh, scene.camera.eye, false);
  const UniformGrid grid(scene.mesh, triangles, kDefaultGridDensity);
  state.counters["cells"] = double(grid.cell_count());
  state.counters["refs/tri"] = double(grid.reference_count()) / double(triangles.size());
  run_cast_frames(state, scene, frame_settings(width, height, threads), grid);
}

void bm_grid_build(benchmark::State& state, const std::string& scene_name) {
  const Scene& scene = scene_named(scene_name);
  const auto triangles = kept_triangles(scene.mesh, scene.camera.eye, false);
  size_t bytes = 0;
  for (auto _ : state) {
    const UniformGrid grid(scene.mesh, triangles, kDefaultGridDensity);
    bytes = grid.bytes();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["grid_MiB"] = double(bytes) / (1 << 20);
}

void bm_brute(benchmark::State& state, const std::string& scene_name, int width, int height,
              int threads) {
  const Scene& scene = scene_named(scene_name);
  const BruteTracer tracer(scene.mesh, kept_triangles(scene.mesh, scene.camera.eye, false));
  run_cast_frames(state, scene, frame_settings(width, height, threads), tracer);
}

// The fixed width raycast:embree's default mode (packet: the device's native width) takes on
// this machine, which the peers are compared at (--print-native-mode).
EmbreeMode native_packet_mode() {
  RTCDevice device = rtcNewDevice("verbose=0");
  if (!device) return EmbreeMode::Packet4;
  const bool w16 = rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED) != 0;
  const bool w8 = rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED) != 0;
  rtcReleaseDevice(device);
  return w16 ? EmbreeMode::Packet16 : w8 ? EmbreeMode::Packet8 : EmbreeMode::Packet4;
}

void register_all() {
  using benchmark::RegisterBenchmark;
  for (int threads : {1, 2}) {
    const std::string suffix = "/threads:" + std::to_string(threads);
    const EmbreeMode mode = kDefaultEmbreeMode;
    for (const ShadingMode shading :
         {ShadingMode::Phong, ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Normal,
          ShadingMode::Depth, ShadingMode::TriangleId, ShadingMode::Barycentric})
      timed_in_ms(
          RegisterBenchmark(("embree_plane/" + std::string(to_string(shading)) + suffix).c_str(),
                            bm_embree_frame, "plane", mode, threads, RTC_BUILD_QUALITY_MEDIUM, true,
                            shading),
          0.5);
    const std::string plane = "plane/" + std::string(to_string(mode)) + suffix;
    timed_in_ms(RegisterBenchmark(("embree_store/" + plane).c_str(), bm_embree_frame, "plane", mode,
                                  threads, RTC_BUILD_QUALITY_MEDIUM, false, ShadingMode::Phong),
                0.5);
    timed_in_ms(
        RegisterBenchmark(("embree_bare/" + plane).c_str(), bm_embree_bare, "plane", mode, threads),
        0.5);
  }
  rvr::bench::register_frame_write_benchmarks();
  // The 4M sphere for the report's peers (bench/raycast/viewer_stream_rounds.sh): full, store
  // and bare frames at the packet width viewer_stream is compared at, raycast:embree's default
  // (the native width), and at 16 for reference.
  const EmbreeMode native = native_packet_mode();
  for (int threads : {1, 2})
    for (const EmbreeMode mode : {native, EmbreeMode::Packet16}) {
      const std::string suffix =
          "sphere4m/" + std::string(to_string(mode)) + "/threads:" + std::to_string(threads);
      timed_in_ms(RegisterBenchmark(("embree/" + suffix).c_str(), bm_embree_frame, "sphere4m", mode,
                                    threads, RTC_BUILD_QUALITY_MEDIUM, true, ShadingMode::Phong),
                  0.5);
      timed_in_ms(
          RegisterBenchmark(("embree_store/" + suffix).c_str(), bm_embree_frame, "sphere4m", mode,
                            threads, RTC_BUILD_QUALITY_MEDIUM, false, ShadingMode::Phong),
          0.5);
      timed_in_ms(RegisterBenchmark(("embree_bare/" + suffix).c_str(), bm_embree_bare, "sphere4m",
                                    mode, threads),
                  0.5);
      if (native == EmbreeMode::Packet16) break;  // the two are one
    }
  for (const char* scene : {"bunny", "sphere1m"}) {
    for (int threads : {1, 2})
      for (const EmbreeMode mode : embree_modes()) {
        if (mode == EmbreeMode::Packet) continue;  // one of the fixed widths below, by another name
        const std::string suffix = std::string(scene) + "/" + std::string(to_string(mode)) +
                                   "/threads:" + std::to_string(threads);
        timed_in_ms(RegisterBenchmark(("embree/" + suffix).c_str(), bm_embree_frame, scene, mode,
                                      threads, RTC_BUILD_QUALITY_MEDIUM, true, ShadingMode::Phong),
                    0.5);
        timed_in_ms(
            RegisterBenchmark(("embree_store/" + suffix).c_str(), bm_embree_frame, scene, mode,
                              threads, RTC_BUILD_QUALITY_MEDIUM, false, ShadingMode::Phong),
            0.5);
        timed_in_ms(RegisterBenchmark(("embree_bare/" + suffix).c_str(), bm_embree_bare, scene,
                                      mode, threads),
                    0.5);
      }
    for (const auto& [quality, name] :
         {std::pair{RTC_BUILD_QUALITY_LOW, "low"}, std::pair{RTC_BUILD_QUALITY_MEDIUM, "medium"},
          std::pair{RTC_BUILD_QUALITY_HIGH, "high"}}) {
      timed_in_ms(RegisterBenchmark((std::string("embree_build/") + scene + "/" + name).c_str(),
                                    bm_embree_build, scene, quality));
      // What the build quality buys in traversal (one thread: CPU time is the thread's own).
      timed_in_ms(
          RegisterBenchmark(
              (std::string("embree_quality/") + scene + "/" + name + "/threads:1").c_str(),
              bm_embree_frame, scene, EmbreeMode::Packet16, 1, quality, true, ShadingMode::Phong),
          0.5);
    }
    for (const auto& [path, name] : {std::pair{ShadePath::Prefetched, "shade_only/"},
                                     std::pair{ShadePath::FetchAndShade, "fetch_and_shade/"},
                                     std::pair{ShadePath::Batch, "shade_batch/"}})
      timed_in_ms(RegisterBenchmark((std::string(name) + scene + "/threads:1").c_str(), bm_shade,
                                    scene, path));
    timed_in_ms(
        RegisterBenchmark((std::string("grid_build/") + scene).c_str(), bm_grid_build, scene));
    for (int threads : {1, 2})
      timed_in_ms(RegisterBenchmark((std::string("grid/") + scene +
                                     "/1920x1080/threads:" + std::to_string(threads))
                                        .c_str(),
                                    bm_grid, scene, 1920, 1080, threads))
          ->Iterations(2);
    // Brute force tests every triangle per ray: small images only.
    const int bw = std::string(scene) == "bunny" ? 96 : 32,
              bh = std::string(scene) == "bunny" ? 72 : 18;
    for (int threads : {1, 2})
      timed_in_ms(
          RegisterBenchmark((std::string("brute/") + scene + "/" + std::to_string(bw) + "x" +
                             std::to_string(bh) + "/threads:" + std::to_string(threads))
                                .c_str(),
                            bm_brute, scene, bw, bh, threads))
          ->Iterations(1);
  }
}

// viewer_stream's camera arguments for our camera of a scene at 1920x1080.
void print_viewer_args(std::string_view scene_name) {
  const Scene& scene = scene_named(scene_name);
  const Camera c = make_camera(scene, frame_settings(1920, 1080, 0));
  const CameraParams& p = c.params();
  std::printf("--vp %.9g %.9g %.9g --vi %.9g %.9g %.9g --vu %.9g %.9g %.9g --fov %.9g\n", p.eye.x,
              p.eye.y, p.eye.z, p.target.x, p.target.y, p.target.z, c.up().x, c.up().y, c.up().z,
              p.fov_y_degrees);
}

void write_obj(std::string_view scene_name, const char* path) {
  const Scene& scene = scene_named(scene_name);
  std::ofstream out(path);
  char line[128];
  for (const glm::vec3& v : scene.mesh.positions) {
    std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", v.x, v.y, v.z);
    out << line;
  }
  for (const glm::vec3& n : scene.mesh.normals) {
    std::snprintf(line, sizeof line, "vn %.6g %.6g %.6g\n", n.x, n.y, n.z);
    out << line;
  }
  for (const glm::uvec3& t : scene.mesh.indices) {
    std::snprintf(line, sizeof line, "f %u//%u %u//%u %u//%u\n", t.x + 1, t.x + 1, t.y + 1, t.y + 1,
                  t.z + 1, t.z + 1);
    out << line;
  }
  if (!out) throw std::runtime_error(std::string("cannot write ") + path);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc == 3 && std::strcmp(argv[1], "--print-viewer-args") == 0) {
      print_viewer_args(argv[2]);
      return 0;
    }
    if (argc == 2 && std::strcmp(argv[1], "--print-native-mode") == 0) {
      std::cout << to_string(native_packet_mode()) << "\n";
      return 0;
    }
    if (argc == 4 && std::strcmp(argv[1], "--write-obj") == 0) {
      write_obj(argv[2], argv[3]);
      return 0;
    }
    register_all();
    rvr::keep_freed_memory_in_heap();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
  } catch (const std::exception& e) {
    std::cerr << "bench_raycast: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

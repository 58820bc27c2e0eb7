// SPDX-License-Identifier: Apache-2.0
#pragma once
// What both bench binaries measure beside their frames:
//   - the full-screen plane: two triangles that cover a 1920x1080 frame, so that every sample
//     is shaded once and nothing else costs much;
//   - the frame's clear alone (raster:tiled's: its slices in parallel) and a memset of the same
//     bytes on the same threads, the floor that clearing and storing a frame are held to.
#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/frame/frame.h"
#include "common/scene/scene.h"
#include "common/scene/scene_loader.h"
#include "common/util/parallel.h"

namespace rvr::bench {

// The full-screen plane, loaded through the JSON scene format as a user would give it.
inline Scene full_screen_plane() {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("rvr_bench_plane_" + std::to_string(getpid()) + ".json");
  {
    std::ofstream out(path);
    out << R"({"meshes":[{"source":"gen:plane?tris=2&jitter=0","scale":4}],)"
        << R"("camera":{"eye":[0,0,2],"target":[0,0,0],"up":[0,1,0],"fov":90,"near":0.1,)"
        << R"("far":10}})";
  }
  Scene scene = load_scene(path.string());
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
  return scene;
}

// fn(slice) for every clear slice of `frame`, in parallel on `threads` threads, as
// raster:tiled schedules its clear.
template <class Fn>
void for_each_clear_slice(const Frame& frame, int threads, const Fn& fn) {
  run_with_threads(threads, [&] {
    tbb::parallel_for(
        tbb::blocked_range<size_t>(0, frame.clear_slice_count(), 1),
        [&](const tbb::blocked_range<size_t>& range) {
          for (size_t slice = range.begin(); slice != range.end(); ++slice) fn(slice);
        },
        tbb::simple_partitioner());
  });
}

// A 1920x1080 frame's colour, depth and id written: by memset (memset) or by its clear.
inline void bm_frame_write(benchmark::State& state, int threads, bool memset) {
  Frame frame = Frame::allocate(1920, 1080, 1, glm::vec3(0.0f), false, nullptr);
  auto write = [&] {
    for_each_clear_slice(frame, threads, [&](size_t slice) {
      if (!memset) return frame.clear_slice(slice, glm::vec3(0.0f));
      const size_t first = slice * Frame::kClearSliceSamples;
      const size_t n = std::min(frame.sample_count(), first + Frame::kClearSliceSamples) - first;
      std::memset(&frame.color[first], 0, n * sizeof(glm::vec3));
      std::memset(&frame.depth[first], 0, n * sizeof(float));
      std::memset(&frame.triangle[first], 0, n * sizeof(uint32_t));
    });
  };
  write();  // warm-up
  for (auto _ : state) {
    write();
    benchmark::DoNotOptimize(frame.color.data());
    benchmark::ClobberMemory();
  }
  state.counters["GB/s"] =
      benchmark::Counter(double(frame.bytes()) * double(state.iterations()),
                         benchmark::Counter::kIsRate, benchmark::Counter::kIs1000);
}

// memset/threads:N and frame_clear/threads:N, for N in 1, 2.
inline void register_frame_write_benchmarks(const std::string& prefix = "") {
  for (int threads : {1, 2})
    for (bool memset : {true, false})
      benchmark::RegisterBenchmark(
          (prefix + (memset ? "memset" : "frame_clear") + "/threads:" + std::to_string(threads))
              .c_str(),
          bm_frame_write, threads, memset)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->MeasureProcessCPUTime()
          ->MinTime(0.3);
}

}  // namespace rvr::bench

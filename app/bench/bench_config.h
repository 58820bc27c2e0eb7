// SPDX-License-Identifier: Apache-2.0
#pragma once
// One configuration of the performance sweep: one renderer on one generated scene at one
// size and sample count, as a sweep group (app/bench/sweep.h) or a crossover
// (app/bench/crossover.h) makes it, `rvr bench-one` takes it, and each result entry carries it
// as "rvr_config" (to_json and from_json, the one form every writer and reader uses).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace rvr {

// How one configuration is measured: `processes` child processes (Google Benchmark's
// repetitions), each rendering `warmup` frames untimed and then `frames` timed ones.
struct Repeats {
  int processes = 1, frames = 1, warmup = 0;
};
// Throws InputError naming `where` unless processes and frames are 1 to 1000 and warmup is 0
// to 1000.
void check_repeats(const Repeats& r, const std::string& where);

// What every configuration of a sweep group (or a crossover) shares.
struct BenchGroup {
  std::string name;    // "triangles_sphere"
  std::string axis;    // what the group varies: triangles, pixels, spp or layers
  std::string family;  // the scene URI with {n} in it ("gen:sphere?tris={n}")
  Repeats repeats;
  bool stream = false;
};

struct BenchConfig {
  std::string group;     // the sweep group it belongs to ("triangles_sphere")
  std::string axis;      // what the group varies: triangles, pixels, spp or layers
  std::string family;    // the scene URI with {n} in it ("gen:sphere?tris={n}")
  std::string renderer;  // a registered name, without "+deferred"
  bool deferred = false;
  uint64_t n = 0;     // the value that replaced {n}
  std::string scene;  // the URI rendered
  int width = 0, height = 0, spp = 1;
  int processes = 1, frames = 1, warmup = 0;  // as Repeats says
  bool stream = false;

  BenchConfig() = default;
  // The configuration of `group` for one renderer ("raster:tiled+deferred") at one n, size and
  // spp; the scene is the group's family with {n} replaced.
  BenchConfig(const BenchGroup& group, const std::string& renderer_label, uint64_t n, int width,
              int height, int spp);

  // "triangles_sphere/raster:tiled+deferred/gen:sphere?tris=1000/1920x1080/spp:1": unique
  // within a sweep, and the benchmark name in the results.
  std::string name() const;
  // "triangles_sphere/gen:sphere?tris=1000/1920x1080/spp:1": the same for every renderer of
  // one group at one scene, size, spp and streaming, the configurations a paired comparison
  // (a crossover, a ratio) holds, whose processes `rvr bench` interleaves.
  std::string pair_key() const;
  Repeats repeats() const { return {processes, frames, warmup}; }
  std::string renderer_label() const;  // "raster:tiled+deferred"
  std::string size_text() const;       // "1920x1080"
  // A file name made of name()'s letters, for the results of one configuration.
  std::string file_stem() const;
  // Whether one measurement serves both: the same renderer, scene, size, spp and streaming
  // (the group and the repeats aside).
  bool renders_the_same_as(const BenchConfig& other) const;

  nlohmann::json to_json() const;
  static BenchConfig from_json(const nlohmann::json& j);  // throws InputError naming the field
};

// "raster:tiled+deferred" -> "raster:tiled": the registered renderer a label names.
std::string renderer_of_label(const std::string& label);

// "gen:sphere?tris={n}" with n = 1000 -> "gen:sphere?tris=1000".
std::string expand_scene(const std::string& family, uint64_t n);

}  // namespace rvr

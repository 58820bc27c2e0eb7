// SPDX-License-Identifier: Apache-2.0
// The performance sweep and its report (app/bench_commands.h): the sweep file's reading, the
// Google Benchmark JSON entries, sharding and merging, the report's crossovers, and the
// report page as a real browser draws it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "app/bench/bench_progress.h"
#include "app/bench/bench_results.h"
#include "app/bench/child_process.h"
#include "app/bench/sweep.h"
#include "app/cli/renderers.h"
#include "tests/common/expect_error.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

using testing::expect_input_error;
using testing::TempFolder;

// The rvr binary with these arguments; returns its exit code and its output.
std::pair<int, std::string> rvr(const std::vector<std::string>& arguments, const TempFolder& dir) {
  std::vector<std::string> argv = {RVR_BINARY};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  const std::string log = dir.path("rvr.log");
  const ChildResult r = run_child(argv, log, 300.0);
  return {r.exit_code, testing::read_file(log)};
}

std::pair<int, std::string> shell(const std::string& line, const TempFolder& dir) {
  const std::string log = dir.path("shell.log");
  const ChildResult r = run_child({"/bin/sh", "-c", line}, log, 300.0);
  return {r.exit_code, testing::read_file(log)};
}

// Four configurations of a few milliseconds each.
const char* kTinySweep = R"({
  "defaults": {"size": ["64x48"], "spp": [1], "repeat": 1, "stream": false},
  "groups": [
    {"name": "tiny", "axis": "triangles", "scene": "gen:sphere?tris={n}", "n": [100, 1000],
     "renderers": ["raycast:embree", "raster:tiled", "gl:not-a-renderer"]}
  ]
})";

std::set<std::string> entry_names(const nlohmann::json& results) {
  std::set<std::string> names;
  for (const nlohmann::json& e : results["benchmarks"]) names.insert(e["name"].get<std::string>());
  return names;
}

TEST(Sweep, ExpandsEachGroupIntoItsProductAndNotesUnknownRenderers) {
  TempFolder dir;
  const std::string path = dir.write("sweep.json", R"({
    "defaults": {"size": ["64x48", "128x96"], "spp": [1], "repeat": 2, "stream": false},
    "limits": {"raycast:brute": {"max_work": 1e6}},
    "groups": [
      {"name": "g", "axis": "triangles", "scene": "gen:soup?tris={n}", "n": [10, 1000],
       "renderers": ["raycast:brute", "raster:tiled+deferred", "gl:not-yet"],
       "quick": {"n": [10], "size": ["64x48"]}},
      {"name": "s", "axis": "triangles", "scene": "gen:sphere?tris={n}", "n": [100],
       "stream": true, "renderers": ["raycast:embree", "raster:tiled"]}
    ]})");
  const RendererRegistry registry = all_renderers();
  const Sweep full = load_sweep(path, false, "", registry);
  std::vector<std::string> names;
  for (const BenchConfig& c : full.configs) names.push_back(c.name());
  // brute: 10 x 64*48 and 10 x 128*96 are within 1e6 samples x triangles, 1000 x ... is not;
  // a ray caster cannot stream, so group s (the default sizes) has raster:tiled only.
  EXPECT_EQ(names,
            (std::vector<std::string>{"g/raycast:brute/gen:soup?tris=10/64x48/spp:1",
                                      "g/raycast:brute/gen:soup?tris=10/128x96/spp:1",
                                      "g/raster:tiled+deferred/gen:soup?tris=10/64x48/spp:1",
                                      "g/raster:tiled+deferred/gen:soup?tris=10/128x96/spp:1",
                                      "g/raster:tiled+deferred/gen:soup?tris=1000/64x48/spp:1",
                                      "g/raster:tiled+deferred/gen:soup?tris=1000/128x96/spp:1",
                                      "s/raster:tiled/gen:sphere?tris=100/64x48/spp:1/stream",
                                      "s/raster:tiled/gen:sphere?tris=100/128x96/spp:1/stream"}));
  EXPECT_TRUE(full.configs[2].deferred);
  EXPECT_EQ(full.configs[2].renderer, "raster:tiled");
  EXPECT_EQ(full.configs[0].repeat, 2);
  ASSERT_EQ(full.notes.size(), 1u);
  EXPECT_NE(full.notes[0].find("gl:not-yet"), std::string::npos);

  const Sweep quick = load_sweep(path, true, "", registry);  // group s has no quick: left out
  EXPECT_EQ(quick.configs.size(), 2u);
  const Sweep only = load_sweep(path, false, "deferred.*128x96", registry);
  EXPECT_EQ(only.configs.size(), 2u);
  // A configuration survives its JSON.
  const BenchConfig back = BenchConfig::from_json(full.configs[6].to_json());
  EXPECT_EQ(back.name(), full.configs[6].name());
  EXPECT_TRUE(back.stream);
}

// A limit with "scene" applies to the groups of that scene only; a renderer's limits may be a
// list, each applying on its own.
TEST(Sweep, ALimitWithASceneKeepsOnlyThatScenesConfigurations) {
  TempFolder dir;
  const std::string path = dir.write("sweep.json", R"({
    "defaults": {"size": ["64x48"], "spp": [1], "repeat": 1, "stream": false},
    "limits": {"raycast:grid": [{"max_triangles": 5000},
                                {"scene": "gen:soup", "max_triangles": 100}]},
    "groups": [
      {"name": "soup", "axis": "triangles", "scene": "gen:soup?tris={n}", "n": [100, 1000],
       "renderers": ["raycast:grid"]},
      {"name": "sphere", "axis": "triangles", "scene": "gen:sphere?tris={n}",
       "n": [1000, 10000], "renderers": ["raycast:grid"]}
    ]})");
  std::vector<std::string> names;
  for (const BenchConfig& c : load_sweep(path, false, "", all_renderers()).configs)
    names.push_back(c.name());
  EXPECT_EQ(names,
            (std::vector<std::string>{"soup/raycast:grid/gen:soup?tris=100/64x48/spp:1",
                                      "sphere/raycast:grid/gen:sphere?tris=1000/64x48/spp:1"}));
}

TEST(Sweep, AMalformedSweepNamesTheFileAndTheField) {
  TempFolder dir;
  const RendererRegistry registry = all_renderers();
  const std::string bad_spp = dir.write("spp.json", R"({"groups": [{"name": "g", "axis": "spp",
      "scene": "gen:sphere?tris={n}", "n": [100], "size": ["8x8"], "spp": [3], "repeat": 1,
      "stream": false, "renderers": ["raster:tiled"]}]})");
  expect_input_error([&] { load_sweep(bad_spp, false, "", registry); }, {"spp.json", "spp", "3"});
  const std::string no_n = dir.write("n.json", R"({"groups": [{"name": "g", "axis": "spp",
      "scene": "gen:sphere?tris={n}", "size": ["8x8"], "spp": [1], "repeat": 1,
      "stream": false, "renderers": ["raster:tiled"]}]})");
  expect_input_error([&] { load_sweep(no_n, false, "", registry); },
                     {"n.json", "group g", "\"n\""});
  const std::string twice = dir.write("twice.json", R"({"groups": [{"name": "g", "axis": "spp",
      "scene": "gen:sphere?tris={n}", "n": [100, 100], "size": ["8x8"], "spp": [1], "repeat": 1,
      "stream": false, "renderers": ["raster:tiled"]}]})");
  expect_input_error([&] { load_sweep(twice, false, "", registry); }, {"twice.json", "twice"});
  expect_input_error([&] { load_sweep(dir.write("x.json", "{"), false, "", registry); },
                     {"x.json", "JSON"});
  expect_input_error([&] { load_sweep(no_n, false, "(", registry); }, {"--only", "("});
}

TEST(SweepFile, TheShippedSweepLoadsWithAQuickPartOfAtLeastEightEntries) {
  const RendererRegistry registry = all_renderers();
  const std::string path = std::string(RVR_SOURCE_DIR) + "/bench/sweep.json";
  const Sweep full = load_sweep(path, false, "", registry);
  const Sweep quick = load_sweep(path, true, "", registry);
  EXPECT_GE(quick.configs.size(), 8u);
  EXPECT_GT(full.configs.size(), 3 * quick.configs.size());
  EXPECT_FALSE(full.crossovers.empty());
  std::set<std::string> axes;
  for (const BenchConfig& c : full.configs) axes.insert(c.axis);
  EXPECT_EQ(axes, (std::set<std::string>{"triangles", "pixels", "spp", "layers", "peers"}));
  // raycast:grid refuses soups of 10^6 triangles (over 2^28 references): the sweep leaves
  // them out, and keeps the smaller ones and the spheres.
  bool grid_soup = false;
  for (const BenchConfig& c : full.configs)
    if (c.renderer == "raycast:grid" && c.family.rfind("gen:soup", 0) == 0) {
      EXPECT_LT(c.n, 1000000u) << c.name();
      grid_soup = true;
    }
  EXPECT_TRUE(grid_soup);
  // The peers outside the registry run after the full sweep, not after the quick one, nor
  // when --only leaves them out.
  EXPECT_EQ(full.peers.value("threads", 0), 2);
  EXPECT_GE(full.peers.value("rounds", 0), 1);
  EXPECT_TRUE(quick.peers.is_null());
  EXPECT_TRUE(load_sweep(path, false, "triangles_sphere", registry).peers.is_null());
  EXPECT_FALSE(load_sweep(path, false, "peers_external", registry).peers.is_null());
}

TEST(SweepFile, PeersNeedWholeThreadsAndRounds) {
  const RendererRegistry registry = all_renderers();
  TempFolder dir;
  for (const char* peers : {R"({"threads": 2})", R"({"threads": 0, "rounds": 1})",
                            R"({"threads": 2, "rounds": 1.5})"}) {
    SCOPED_TRACE(peers);
    const std::string path =
        dir.write("p.json", std::string(R"({"groups": [], "peers": )") + peers + "}");
    expect_input_error([&] { load_sweep(path, false, "", registry); }, {"p.json", "the peers"});
  }
}

// scripts/lecture.sh's sweep (docs/lecture.md's row on time against N and pixels): the two
// fast loop orders over triangles and pixels, and the crossover over N.
TEST(SweepFile, TheLecturesSweepLoadsWithBothAxesAndItsCrossover) {
  const RendererRegistry registry = all_renderers();
  const Sweep s =
      load_sweep(std::string(RVR_SOURCE_DIR) + "/bench/lecture_sweep.json", false, "", registry);
  std::set<std::string> axes, renderers;
  for (const BenchConfig& c : s.configs) {
    axes.insert(c.axis);
    renderers.insert(c.renderer);
  }
  EXPECT_EQ(axes, (std::set<std::string>{"triangles", "pixels"}));
  EXPECT_EQ(renderers, (std::set<std::string>{"raycast:embree", "raster:tiled"}));
  ASSERT_EQ(s.crossovers.size(), 1u);
  EXPECT_EQ(s.crossovers[0]["a"], "raycast:embree");
}

TEST(BenchEntry, FrameLeavesARayCastersBuildOutAndKeepsARasterizersIn) {
  const nlohmann::json stats = {
      {"seconds",
       {{"load", 0.5}, {"build", 0.010}, {"render", 0.004}, {"shade", 0.001}, {"write", 0.2}}},
      {"counters", {{"rays", 3072}}},
      {"memory",
       {{"framebuffers", {{"current_bytes", 0}, {"peak_bytes", 1000}}},
        {"total", {{"current_bytes", 0}, {"peak_bytes", 5000}}}}},
      {"triangles", 100},
      {"process_baseline_rss_bytes", 10000},
      {"render_peak_rss_bytes", 16000},
      {"process_startup_seconds", 0.07}};
  ChildResult child;
  child.wall_seconds = 1.0;
  BenchConfig c({"g", "triangles", "gen:sphere?tris={n}", 2}, "raycast:embree", 100, 64, 48, 1);
  const nlohmann::json ray = bench_entry(c, stats, child);
  EXPECT_NEAR(ray["real_time"].get<double>(), 5.0, 1e-9);
  EXPECT_NEAR(ray["build_ms"].get<double>(), 10.0, 1e-9);
  EXPECT_EQ(ray["build_per_scene"], 1);
  EXPECT_EQ(ray["time_unit"], "ms");
  EXPECT_EQ(ray["iterations"], 2);
  EXPECT_EQ(ray["rss_above_baseline_bytes"], 6000);
  EXPECT_EQ(ray["ledger_total_peak_bytes"], 5000);
  EXPECT_EQ(ray["rays"], 3072);
  // 1 s of wall: starting 0.07, load 0.5, write 0.2, 2 x 15 ms of frames, and 0.2 s besides.
  EXPECT_NEAR(ray["startup_ms"].get<double>(), 70.0, 1e-9);
  EXPECT_NEAR(ray["unaccounted_ms"].get<double>(), 200.0, 1e-6);
  c.renderer = "raster:tiled";
  EXPECT_NEAR(bench_entry(c, stats, child)["real_time"].get<double>(), 15.0, 1e-9);
}

TEST(BenchProgress, EstimatesTheTimeLeftFromHowTheFinishedOnesCompared) {
  std::ostringstream plain;
  BenchProgress progress(plain, false);
  for (double estimate : {1.0, 1.0, 2.0}) progress.expect(estimate);
  EXPECT_DOUBLE_EQ(progress.seconds_left(0.0), 4.0);  // nothing measured: the estimates
  progress.start("first", 1.0);
  progress.finish("12 ms per frame", 3.0);            // three times its estimate
  EXPECT_DOUBLE_EQ(progress.seconds_left(0.0), 9.0);  // so 3 x the 3 still to come
  EXPECT_DOUBLE_EQ(progress.seconds_left(4.0), 5.0);  // less what the running one has had
  EXPECT_EQ(plain.str(), "[1/3] first: 12 ms per frame (3s, about 9s left)\n");
  EXPECT_EQ(ProgressLine::duration(3725), "1h02m");
  EXPECT_EQ(ProgressLine::duration(192), "3m12s");

  std::ostringstream terminal;
  BenchProgress bar(terminal, true);
  bar.expect(1.0);
  bar.expect(1.0);
  bar.start("running/config", 1.0);
  bar.tick(0.5);
  // A bar of 24: empty, then half full.
  EXPECT_NE(terminal.str().find("\r\033[K[" + std::string(24, '.') + "] 0/2 running/config"),
            std::string::npos)
      << terminal.str();
  bar.finish("done", 1.0);
  EXPECT_NE(terminal.str().rfind("[" + std::string(12, '#') + std::string(12, '.') + "] 1/2"),
            std::string::npos)
      << terminal.str();
  EXPECT_EQ(terminal.str().find('\n'), std::string::npos) << "redrawn in place";
}

// Writes a results file of the given entries, as from a build with this id.
std::string results_file(const TempFolder& dir, const std::string& name, const std::string& id,
                         const std::vector<std::string>& entries) {
  nlohmann::json list = nlohmann::json::array();
  for (const std::string& e : entries) list.push_back({{"name", e}, {"real_time", 1.0}});
  return dir.write(
      name,
      nlohmann::json{{"context", {{"rvr_build", {{"id", id}}}}}, {"benchmarks", list}}.dump());
}

TEST(BenchMerge, RefusesDuplicatesAndOtherBuildsNamingTheFiles) {
  TempFolder dir;
  const std::string a = results_file(dir, "a.json", "1234", {"x", "y"});
  const std::string b = results_file(dir, "b.json", "1234", {"z"});
  const std::string again = results_file(dir, "again.json", "1234", {"z"});
  const std::string other = results_file(dir, "other.json", "9999", {"w"});
  EXPECT_EQ(merge_result_files({a, b})["benchmarks"].size(), 3u);
  expect_input_error([&] { merge_result_files({a, b, again}); }, {"z", "b.json", "again.json"});
  expect_input_error(
      [&] {
        merge_result_files({a, other});
      },
      {"other.json", "a.json", "9999", "another build"});
  expect_input_error([&] { merge_result_files({dir.write("n.json", "{\"a\": 1}")}); },
                     {"n.json", "not a results file"});
}

TEST(BenchSharding, TwoShardsOfTheListMergeToTheEntriesOfOneRun) {
  TempFolder dir;
  const std::string sweep = dir.write("sweep.json", kTinySweep);
  // One run of the whole sweep.
  const auto [whole_exit, whole_log] =
      rvr({"bench", "--sweep", sweep, "--out", dir.path("whole")}, dir);
  ASSERT_EQ(whole_exit, 0) << whole_log;
  EXPECT_NE(whole_log.find("gl:not-a-renderer is not registered"), std::string::npos) << whole_log;
  const nlohmann::json whole = merge_result_files({dir.path("whole/results.json")});
  ASSERT_EQ(whole["benchmarks"].size(), 4u);
  EXPECT_EQ(merge_result_files({dir.path("whole/tiny.json")})["benchmarks"].size(), 4u);

  // The same as the commands of --list, half of them into one folder, half into another.
  std::vector<std::string> commands;
  for (const char* shard : {"shard1", "shard2"}) {
    const auto [list_exit, list] =
        rvr({"bench", "--sweep", sweep, "--list", "--out", dir.path(shard)}, dir);
    ASSERT_EQ(list_exit, 0) << list;
    std::istringstream lines(list);
    std::vector<std::string> mine;
    for (std::string line; std::getline(lines, line);)
      if (!line.empty() && line[0] != '#') mine.push_back(line);
    ASSERT_EQ(mine.size(), 4u) << list;
    const size_t half = mine.size() / 2;
    if (commands.empty())
      commands.insert(commands.end(), mine.begin(), mine.begin() + long(half));
    else
      commands.insert(commands.end(), mine.begin() + long(half), mine.end());
  }
  std::string script;
  for (const std::string& c : commands) script += c + " && ";
  const auto [shard_exit, shard_log] = shell(script + "true", dir);
  ASSERT_EQ(shard_exit, 0) << shard_log;
  std::vector<std::string> files;
  for (const char* shard : {"shard1", "shard2"})
    for (const auto& f : std::filesystem::directory_iterator(dir.path(shard)))
      files.push_back(f.path().string());
  EXPECT_EQ(files.size(), 4u);
  const nlohmann::json sharded = merge_result_files(files);
  EXPECT_EQ(entry_names(sharded), entry_names(whole));
  for (const nlohmann::json& e : sharded["benchmarks"]) {
    EXPECT_FALSE(e.value("error_occurred", false)) << e.dump();
    EXPECT_GT(e["real_time"].get<double>(), 0.0) << e["name"];
    EXPECT_GT(e["rss_above_baseline_bytes"].get<int64_t>(), 0) << e["name"];
    EXPECT_GT(e["ledger_framebuffers_peak_bytes"].get<int64_t>(), 0) << e["name"];
  }
  // The whole run's file and a shard's hold the same entries: merging them is refused.
  const auto [dup_exit, dup_log] =
      rvr({"report", dir.path("whole/results.json"), files[0], "--out", dir.path("r")}, dir);
  EXPECT_EQ(dup_exit, 1);
  EXPECT_NE(dup_log.find("again in"), std::string::npos) << dup_log;
}

}  // namespace
}  // namespace rvr

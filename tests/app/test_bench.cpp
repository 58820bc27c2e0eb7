// SPDX-License-Identifier: Apache-2.0
// The performance sweep and its report (app/bench_commands.h): the sweep file's reading, the
// Google Benchmark JSON entries, sharding and merging, the report's crossovers, and the
// report page as a real browser draws it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include "app/bench/bench_progress.h"
#include "app/bench/bench_results.h"
#include "app/bench/child_process.h"
#include "app/bench/interleave.h"
#include "app/bench/repetitions.h"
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

// Four configurations of a few milliseconds each (two pairs), two processes of two frames
// after one warm-up frame each.
const char* kTinySweep = R"({
  "defaults": {"size": ["32x32"], "spp": [1], "processes": 2, "frames": 2, "warmup": 1,
               "stream": false},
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
    "defaults": {"size": ["64x48", "128x96"], "spp": [1], "processes": 4, "frames": 2,
                 "warmup": 1, "stream": false, "quick": {"processes": 2, "frames": 1}},
    "limits": {"raycast:brute": {"max_work": 1e6}},
    "groups": [
      {"name": "g", "axis": "triangles", "scene": "gen:soup?tris={n}", "n": [10, 1000],
       "renderers": ["raycast:brute", "raster:tiled+deferred", "gl:not-yet"],
       "quick": {"n": [10], "size": ["64x48"]}},
      {"name": "s", "axis": "triangles", "scene": "gen:sphere?tris={n}", "n": [100],
       "stream": true, "processes": 2, "warmup": 0, "renderers": ["raycast:embree", "raster:tiled"]}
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
  // The repeats: the defaults', a group's own over them.
  EXPECT_EQ(full.configs[0].processes, 4);
  EXPECT_EQ(full.configs[0].frames, 2);
  EXPECT_EQ(full.configs[0].warmup, 1);
  EXPECT_EQ(full.configs[6].processes, 2);
  EXPECT_EQ(full.configs[6].frames, 2);
  EXPECT_EQ(full.configs[6].warmup, 0);
  // One pair per group, scene, size and spp: the renderers of g at 10 triangles and 64x48.
  EXPECT_EQ(full.configs[0].pair_key(), full.configs[2].pair_key());
  EXPECT_NE(full.configs[0].pair_key(), full.configs[1].pair_key());
  ASSERT_EQ(full.notes.size(), 1u);
  EXPECT_NE(full.notes[0].find("gl:not-yet"), std::string::npos);

  const Sweep quick = load_sweep(path, true, "", registry);  // group s has no quick: left out
  EXPECT_EQ(quick.configs.size(), 2u);
  // the defaults' quick repeats where the group has none of its own
  EXPECT_EQ(quick.configs[0].processes, 2);
  EXPECT_EQ(quick.configs[0].frames, 1);
  EXPECT_EQ(quick.configs[0].warmup, 1);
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
    "defaults": {"size": ["64x48"], "spp": [1], "processes": 1, "frames": 1, "warmup": 0,
                 "stream": false},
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
      "scene": "gen:sphere?tris={n}", "n": [100], "size": ["8x8"], "spp": [3], "processes": 1, "frames": 1, "warmup": 0,
      "stream": false, "renderers": ["raster:tiled"]}]})");
  expect_input_error([&] { load_sweep(bad_spp, false, "", registry); }, {"spp.json", "spp", "3"});
  const std::string no_n = dir.write("n.json", R"({"groups": [{"name": "g", "axis": "spp",
      "scene": "gen:sphere?tris={n}", "size": ["8x8"], "spp": [1], "processes": 1, "frames": 1, "warmup": 0,
      "stream": false, "renderers": ["raster:tiled"]}]})");
  expect_input_error([&] { load_sweep(no_n, false, "", registry); },
                     {"n.json", "group g", "\"n\""});
  const std::string twice = dir.write("twice.json", R"({"groups": [{"name": "g", "axis": "spp",
      "scene": "gen:sphere?tris={n}", "n": [100, 100], "size": ["8x8"], "spp": [1], "processes": 1, "frames": 1, "warmup": 0,
      "stream": false, "renderers": ["raster:tiled"]}]})");
  expect_input_error([&] { load_sweep(twice, false, "", registry); }, {"twice.json", "twice"});
  expect_input_error([&] { load_sweep(dir.write("x.json", "{"), false, "", registry); },
                     {"x.json", "JSON"});
  expect_input_error([&] { load_sweep(no_n, false, "(", registry); }, {"--only", "("});
  const std::string no_processes = dir.write("k.json", R"({"groups": [{"name": "g",
      "axis": "spp", "scene": "gen:sphere?tris={n}", "n": [100], "size": ["8x8"], "spp": [1],
      "processes": 0, "frames": 1, "warmup": 0, "stream": false,
      "renderers": ["raster:tiled"]}]})");
  expect_input_error([&] { load_sweep(no_processes, false, "", registry); },
                     {"k.json", "group g", "\"processes\" must be 1 to 1000, got 0"});
  const std::string half_frames = dir.write("m.json", R"({"groups": [{"name": "g",
      "axis": "spp", "scene": "gen:sphere?tris={n}", "n": [100], "size": ["8x8"], "spp": [1],
      "processes": 1, "frames": 1.5, "warmup": 0, "stream": false,
      "renderers": ["raster:tiled"]}]})");
  expect_input_error([&] { load_sweep(half_frames, false, "", registry); },
                     {"m.json", "group g", "whole number", "1.5"});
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
  // Two timed frames: build 10 and 12 ms, render 4 and 6 ms, shade 1 ms each.
  const nlohmann::json stats = {
      {"seconds",
       {{"load", 0.5}, {"build", 0.011}, {"render", 0.005}, {"shade", 0.001}, {"write", 0.2}}},
      {"frame_seconds",
       {{"load", {0.0, 0.0}},
        {"build", {0.010, 0.012}},
        {"render", {0.004, 0.006}},
        {"shade", {0.001, 0.001}},
        {"write", {0.0, 0.0}}}},
      {"warmup", 1},
      {"timed_wall_seconds", 0.040},
      {"timed_cpu_seconds", 0.060},
      {"warmup_wall_seconds", 0.020},
      {"counters", {{"rays", 3072}}},
      {"text", {{"gl_version", "4.5 Mesa 22.3.6"}}},
      {"memory",
       {{"framebuffers", {{"current_bytes", 0}, {"peak_bytes", 1000}}},
        {"total", {{"current_bytes", 0}, {"peak_bytes", 5000}}}}},
      {"triangles", 100},
      {"process_baseline_rss_bytes", 10000},
      {"render_peak_rss_bytes", 16000},
      {"process_startup_seconds", 0.07}};
  ChildResult child;
  child.wall_seconds = 1.0;
  BenchConfig c({"g", "triangles", "gen:sphere?tris={n}", {3, 2, 1}}, "raycast:embree", 100, 64, 48,
                1);
  const nlohmann::json ray = bench_entry(c, stats, child);
  // a ray caster's frames: render + shade, 5 and 7 ms; real_time their mean
  EXPECT_EQ(ray["frame_ms"].size(), 2u);
  EXPECT_NEAR(ray["frame_ms"][0].get<double>(), 5.0, 1e-9);
  EXPECT_NEAR(ray["frame_ms"][1].get<double>(), 7.0, 1e-9);
  EXPECT_NEAR(ray["real_time"].get<double>(), 6.0, 1e-9);
  EXPECT_NEAR(ray["cpu_time"].get<double>(), 30.0, 1e-9) << "60 ms of CPU over two frames";
  EXPECT_NEAR(ray["cpu_utilisation"].get<double>(), 1.5, 1e-9);
  EXPECT_NEAR(ray["build_ms"].get<double>(), 11.0, 1e-9);
  EXPECT_EQ(ray["build_per_scene"], 1);
  EXPECT_EQ(ray["time_unit"], "ms");
  EXPECT_EQ(ray["run_type"], "iteration");
  EXPECT_EQ(ray["iterations"], 2) << "the timed frames";
  EXPECT_EQ(ray["repetitions"], 3);
  EXPECT_EQ(ray["warmup_frames"], 1);
  EXPECT_EQ(ray["pair"], "g/gen:sphere?tris=100/64x48/spp:1");
  EXPECT_EQ(ray["rss_above_baseline_bytes"], 6000);
  EXPECT_EQ(ray["ledger_total_peak_bytes"], 5000);
  EXPECT_EQ(ray["rays"], 3072);
  EXPECT_EQ(ray["gl_version"], "4.5 Mesa 22.3.6");
  // 1 s of wall: starting 0.07, load 0.5, write 0.2, frames 0.02 + 0.04, and 0.17 s besides.
  EXPECT_NEAR(ray["startup_ms"].get<double>(), 70.0, 1e-9);
  EXPECT_NEAR(ray["unaccounted_ms"].get<double>(), 170.0, 1e-6);
  // a rasterizer's frames hold its build: 15 and 19 ms
  c.renderer = "raster:tiled";
  const nlohmann::json raster = bench_entry(c, stats, child);
  EXPECT_NEAR(raster["frame_ms"][1].get<double>(), 19.0, 1e-9);
  EXPECT_NEAR(raster["real_time"].get<double>(), 17.0, 1e-9);
  // and the context names Mesa's version from such an entry
  nlohmann::json context = {{"rvr_build", {{"libraries", nlohmann::json::object()}}}};
  add_run_versions(context, nlohmann::json::array({raster}));
  EXPECT_EQ(context["rvr_build"]["libraries"]["mesa"], "22.3.6");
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

// A results file of one configuration's two repetitions, from this host and build, measured
// as `processes` x 2 frames.
std::string repetitions_file(const TempFolder& dir, const std::string& name,
                             const std::string& host, const std::string& entry, int processes) {
  const nlohmann::json config = {
      {"group", "g"}, {"processes", processes}, {"frames", 2}, {"warmup", 1}};
  nlohmann::json list = nlohmann::json::array();
  for (int k = 0; k < 2; ++k)
    list.push_back({{"name", entry},
                    {"run_type", "iteration"},
                    {"repetition_index", k},
                    {"real_time", 1.0},
                    {"rvr_config", config}});
  const nlohmann::json context = {{"host_name", host},
                                  {"rvr_machine", {{"cpu_model", "Some CPU"}, {"threads", 2}}},
                                  {"rvr_build", {{"id", "1234"}}}};
  return dir.write(name, nlohmann::json{{"context", context}, {"benchmarks", list}}.dump());
}

TEST(BenchMerge, RefusesOtherMachinesAndRepeatSettingsUnlessAllowedMixed) {
  TempFolder dir;
  const std::string a = repetitions_file(dir, "a.json", "here", "g/x", 2);
  const std::string b = repetitions_file(dir, "b.json", "here", "g/y", 2);
  const std::string elsewhere = repetitions_file(dir, "elsewhere.json", "there", "g/z", 2);
  const std::string more = repetitions_file(dir, "more.json", "here", "g/w", 5);
  // One file's repetitions share a name; two files of one machine and settings merge.
  const nlohmann::json ab = merge_result_files({a, b});
  EXPECT_EQ(ab["benchmarks"].size(), 4u);
  EXPECT_EQ(ab["context"]["rvr_machines"], nlohmann::json::array({"here: Some CPU, 2 threads"}));
  EXPECT_EQ(ab["benchmarks"][3]["rvr_machine"], "here: Some CPU, 2 threads");
  expect_input_error(
      [&] {
        merge_result_files({a, elsewhere});
      },
      {"elsewhere.json", "a.json", "another machine", "there: Some CPU", "here: Some CPU",
       "--allow-mixed"});
  expect_input_error(
      [&] {
        merge_result_files({a, more});
      },
      {"more.json", "a.json", "group g", "5 processes x 2 frames after 1 warm-up",
       "2 processes x 2 frames after 1 warm-up", "--allow-mixed"});
  // Allowed mixed: every entry names its machine, the context every machine.
  const nlohmann::json mixed = merge_result_files({a, elsewhere, more}, true);
  EXPECT_EQ(mixed["benchmarks"].size(), 6u);
  EXPECT_EQ(mixed["benchmarks"][2]["rvr_machine"], "there: Some CPU, 2 threads");
  EXPECT_EQ(mixed["context"]["rvr_machines"].size(), 2u);
  EXPECT_EQ(mixed["context"]["allow_mixed"], true);
  // rvr report refuses before it writes anything, and merges with --allow-mixed.
  const auto [refused, refused_log] = rvr({"report", a, elsewhere, "--out", dir.path("r")}, dir);
  EXPECT_EQ(refused, 1);
  EXPECT_NE(refused_log.find("another machine"), std::string::npos) << refused_log;
  EXPECT_FALSE(std::filesystem::exists(dir.path("r")));
  const std::string script = dir.write("ok.sh", "exit 0\n");  // in place of the report writer
  const auto [allowed, allowed_log] =
      rvr({"report", a, elsewhere, "--allow-mixed", "--out", dir.path("r"), "--script", script,
           "--python", "/bin/sh"},
          dir);
  EXPECT_EQ(allowed, 0) << allowed_log;
  const nlohmann::json written =
      nlohmann::json::parse(testing::read_file(dir.path("r/results.json")));
  EXPECT_EQ(written["benchmarks"][2]["rvr_machine"], "there: Some CPU, 2 threads");
  EXPECT_EQ(written["context"]["allow_mixed"], true);
  // a merged file merged again keeps each entry's machine
  EXPECT_EQ(merge_result_files({dir.path("r/results.json")})["benchmarks"][2]["rvr_machine"],
            "there: Some CPU, 2 threads");
}

// One `rvr bench` of the tiny sweep for the tests below (each child takes a second or so).
class BenchRun : public ::testing::Test {
 protected:
  static constexpr uint64_t kSeed = 20261218;
  static void SetUpTestSuite() {
    dir_ = new TempFolder;
    sweep_ = dir_->write("sweep.json", kTinySweep);
    std::tie(exit_code_, log_) = rvr(
        {"bench", "--sweep", sweep_, "--seed", std::to_string(kSeed), "--out", dir_->path("whole")},
        *dir_);
    if (exit_code_ == 0) results_ = merge_result_files({dir_->path("whole/results.json")});
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  void SetUp() override { ASSERT_EQ(exit_code_, 0) << log_; }

  // The entries of one run_type ("iteration" or "aggregate").
  static std::vector<nlohmann::json> of_type(const std::string& type) {
    std::vector<nlohmann::json> out;
    for (const nlohmann::json& e : results_["benchmarks"])
      if (e["run_type"] == type) out.push_back(e);
    return out;
  }

  static TempFolder* dir_;
  static std::string sweep_, log_;
  static int exit_code_;
  static nlohmann::json results_;
};
TempFolder* BenchRun::dir_ = nullptr;
std::string BenchRun::sweep_, BenchRun::log_;
int BenchRun::exit_code_ = -1;
nlohmann::json BenchRun::results_;

TEST_F(BenchRun, KeepsEveryTimedFrameOfEveryProcess) {
  EXPECT_NE(log_.find("gl:not-a-renderer is not registered"), std::string::npos) << log_;
  EXPECT_NE(log_.find("seed " + std::to_string(kSeed)), std::string::npos) << log_;
  const std::vector<nlohmann::json> reps = of_type("iteration");
  // 4 configurations x 2 processes, each with its 2 timed frames (the warm-up left out)
  ASSERT_EQ(reps.size(), 8u);
  std::map<std::string, std::set<int>> indices;
  for (const nlohmann::json& e : reps) {
    SCOPED_TRACE(e["name"].get<std::string>());
    EXPECT_FALSE(e.value("error_occurred", false)) << e.dump();
    EXPECT_EQ(e["run_name"], e["name"]);
    EXPECT_EQ(e["repetitions"], 2);
    EXPECT_EQ(e["iterations"], 2);
    EXPECT_EQ(e["time_unit"], "ms");
    EXPECT_EQ(e["warmup_frames"], 1);
    ASSERT_EQ(e["frame_ms"].size(), 2u);
    std::vector<double> frames = e["frame_ms"];
    EXPECT_NEAR(e["real_time"].get<double>(), (frames[0] + frames[1]) / 2, 1e-9);
    EXPECT_GT(e["cpu_time"].get<double>(), 0.0);
    EXPECT_GT(e["rss_above_baseline_bytes"].get<int64_t>(), 0);
    EXPECT_GT(e["ledger_framebuffers_peak_bytes"].get<int64_t>(), 0);
    EXPECT_EQ(e["pair"], BenchConfig::from_json(e["rvr_config"]).pair_key());
    indices[e["name"]].insert(e["repetition_index"].get<int>());
  }
  EXPECT_EQ(indices.size(), 4u);
  for (const auto& [name, ks] : indices) EXPECT_EQ(ks, (std::set<int>{0, 1})) << name;
  // The same entries, split by group, in the group's file.
  EXPECT_EQ(merge_result_files({dir_->path("whole/tiny.json")})["benchmarks"].size(),
            results_["benchmarks"].size());
}

TEST_F(BenchRun, AggregatesAreTheStatisticsOfTheRepetitions) {
  const std::vector<nlohmann::json> reps = of_type("iteration");
  const std::vector<nlohmann::json> aggregates = of_type("aggregate");
  ASSERT_EQ(aggregates.size(), 16u) << "mean, median, stddev and cv of each configuration";
  for (const nlohmann::json& a : aggregates) {
    SCOPED_TRACE(a["name"].get<std::string>());
    std::vector<double> real, build;
    for (const nlohmann::json& e : reps)
      if (e["name"] == a["run_name"]) {
        real.push_back(e["real_time"]);
        build.push_back(e["build_ms"]);
      }
    ASSERT_EQ(real.size(), 2u);
    const std::string stat = a["aggregate_name"];
    EXPECT_EQ(a["name"], a["run_name"].get<std::string>() + "_" + stat);
    double (*f)(const std::vector<double>&) = stat == "mean"     ? mean_of
                                              : stat == "stddev" ? stddev_of
                                              : stat == "cv"     ? cv_of
                                                                 : nullptr;
    const double want = f ? f(real) : median_of(real);
    EXPECT_DOUBLE_EQ(a["real_time"].get<double>(), want);
    EXPECT_DOUBLE_EQ(a["build_ms"].get<double>(), f ? f(build) : median_of(build));
    EXPECT_EQ(a["aggregate_unit"], stat == "cv" ? "percentage" : "time");
  }
}

TEST_F(BenchRun, PairsAlternateInTheOrderItsSeedGives) {
  // The global order: each process once, 0 to 7.
  std::map<int, nlohmann::json> by_order;
  for (const nlohmann::json& e : of_type("iteration")) by_order[e["order_index"]] = e;
  ASSERT_EQ(by_order.size(), 8u);
  EXPECT_EQ(by_order.begin()->first, 0);
  EXPECT_EQ(by_order.rbegin()->first, 7);
  // Each pair (the two renderers at one n) runs its rounds in turn: in every round both
  // renderers, in round_order's order for the recorded seed.
  const uint64_t seed = results_["context"]["rvr_run"]["seed"];
  EXPECT_EQ(seed, kSeed);
  std::vector<nlohmann::json> in_order;
  for (const auto& [index, e] : by_order) in_order.push_back(e);
  const Sweep sweep = load_sweep(sweep_, false, "", all_renderers());
  size_t at = 0;
  for (const Pair& pair : pairs_of(sweep.configs)) {
    for (int round = 0; round < 2; ++round)
      for (size_t m : round_order(seed, pair.key, round, pair.members.size())) {
        ASSERT_LT(at, in_order.size());
        EXPECT_EQ(in_order[at]["name"], sweep.configs[pair.members[m]].name()) << at;
        EXPECT_EQ(in_order[at]["repetition_index"], round) << at;
        EXPECT_EQ(in_order[at]["pair"], pair.key);
        ++at;
      }
  }
  EXPECT_EQ(at, 8u);
}

TEST_F(BenchRun, RecordsTheNoiseAroundEachProcessAndTheMachine) {
  for (const nlohmann::json& e : of_type("iteration")) {
    SCOPED_TRACE(e["name"].get<std::string>());
    const nlohmann::json& noise = e["noise"];
    EXPECT_EQ(noise["load_avg_before"].size(), 3u);
    EXPECT_EQ(noise["load_avg_after"].size(), 3u);
    EXPECT_GE(noise["other_cpu_ms"].get<double>(), 0.0);
    EXPECT_GE(noise["other_cpus"].get<double>(), 0.0);
    EXPECT_GT(e["cpu_utilisation"].get<double>(), 0.0);
    // noisy exactly where noise_reason says so
    EXPECT_EQ(e.value("noisy", false), !noise_reason(e).empty());
  }
  const nlohmann::json& context = results_["context"];
  EXPECT_FALSE(context["rvr_machine"].value("cpu_model", "").empty());
  EXPECT_FALSE(context["rvr_build"].value("git_describe", "").empty());
  EXPECT_FALSE(context["rvr_build"]["libraries"].value("embree", "").empty());
  EXPECT_EQ(context["rvr_run"]["quick"], false);
  EXPECT_TRUE(context["rvr_run"]["until_stable_cv"].is_null());
}

TEST_F(BenchRun, SamplesCsvHasOneRowPerTimedFrame) {
  std::istringstream csv(testing::read_file(dir_->path("whole/samples.csv")));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "name,group,renderer,n,pixels,spp,process,frame,order_index,ms");
  std::map<std::pair<int, int>, double> ms;  // (order_index, frame) -> ms
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    std::vector<std::string> cells;
    std::istringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 10u) << line;
    EXPECT_EQ(cells[1], "tiny");
    EXPECT_EQ(cells[4], "1024");
    ms[std::make_pair(std::stoi(cells[8]), std::stoi(cells[7]))] = std::stod(cells[9]);
  }
  EXPECT_EQ(rows, 8 * 2);
  for (const nlohmann::json& e : of_type("iteration"))
    for (int f = 0; f < 2; ++f) {
      const std::pair<int, int> key(e["order_index"].get<int>(), f);
      EXPECT_EQ(ms[key], e["frame_ms"][f].get<double>());
    }
}

// Google Benchmark's own tools/compare.py (Debian's libbenchmark-tools) reads the results as
// its own: a row per configuration, the aggregates, and its U test over the repetitions.
TEST_F(BenchRun, GoogleBenchmarksComparePyReadsTheResults) {
  const char* compare = "/usr/share/benchmark/compare.py";
  if (!std::filesystem::exists(compare))
    GTEST_SKIP() << "no " << compare << ": scripts/setup.sh installs libbenchmark-tools";
  const std::string results = dir_->path("whole/results.json");
  const auto [code, out] = shell(std::string("/usr/bin/python3 ") + compare +
                                     " --no-color benchmarks " + results + " " + results,
                                 *dir_);
  ASSERT_EQ(code, 0) << out;
  EXPECT_NE(out.find("tiny/raster:tiled/gen:sphere?tris=100/32x32/spp:1_median"), std::string::npos)
      << out;
  EXPECT_NE(out.find("_pvalue"), std::string::npos) << "its U test ran:\n" << out;
  EXPECT_NE(out.find("OVERALL_GEOMEAN"), std::string::npos) << out;
}

TEST_F(BenchRun, TwoShardsOfTheListMergeToTheEntriesOfOneRun) {
  const TempFolder& dir = *dir_;
  // The same as the commands of --list, half of them into one folder, half into another.
  std::vector<std::string> commands;
  for (const char* shard : {"shard1", "shard2"}) {
    const auto [list_exit, list] =
        rvr({"bench", "--sweep", sweep_, "--list", "--out", dir.path(shard)}, dir);
    ASSERT_EQ(list_exit, 0) << list;
    std::istringstream lines(list);
    std::vector<std::string> mine;
    for (std::string line; std::getline(lines, line);)
      if (!line.empty() && line[0] != '#') mine.push_back(line);
    ASSERT_EQ(mine.size(), 4u) << list;
    EXPECT_NE(mine[0].find("--processes 2 --frames 2 --warmup 1"), std::string::npos) << mine[0];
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
  EXPECT_EQ(entry_names(sharded), entry_names(results_));
  EXPECT_EQ(sharded["benchmarks"].size(), results_["benchmarks"].size());
  for (const nlohmann::json& e : sharded["benchmarks"]) {
    EXPECT_FALSE(e.value("error_occurred", false)) << e.dump();
    if (e["run_type"] == "iteration") {
      EXPECT_GT(e["real_time"].get<double>(), 0.0) << e["name"];
      EXPECT_EQ(e["frame_ms"].size(), 2u) << e["name"];
    }
  }
  // The whole run's file and a shard's hold the same entries: merging them is refused.
  const auto [dup_exit, dup_log] =
      rvr({"report", dir.path("whole/results.json"), files[0], "--out", dir.path("r")}, dir);
  EXPECT_EQ(dup_exit, 1);
  EXPECT_NE(dup_log.find("again in"), std::string::npos) << dup_log;
}

TEST(BenchList, UntilStableTravelsToEachListedCommand) {
  TempFolder dir;
  const std::string sweep = dir.write("sweep.json", kTinySweep);
  for (const auto& [given, expected] :
       std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--until-stable"}, "--until-stable=5 --stable-budget 300"},
           {{"--until-stable=2.5", "--stable-budget", "60"},
            "--until-stable=2.5 --stable-budget 60"},
           {{}, ""}}) {
    std::vector<std::string> args = {"bench", "--sweep", sweep, "--list", "--out", dir.path("o")};
    args.insert(args.end(), given.begin(), given.end());
    const auto [code, out] = rvr(args, dir);
    ASSERT_EQ(code, 0) << out;
    if (expected.empty())
      EXPECT_EQ(out.find("--until-stable"), std::string::npos) << out;
    else
      EXPECT_NE(out.find(expected), std::string::npos) << out;
  }
  const auto [bad, bad_out] = rvr({"bench", "--sweep", sweep, "--until-stable=150", "--list"}, dir);
  EXPECT_EQ(bad, 2) << "a misused command line";
  EXPECT_NE(bad_out.find("--until-stable must be a CV of 0 to 100"), std::string::npos) << bad_out;
}

// bench-one --until-stable with a budget spent before its configured processes end: those
// processes and no more, and the threshold in the results' context.
TEST(BenchOne, UntilStableStopsAtTheBudget) {
  TempFolder dir;
  const auto [code, out] = rvr({"bench-one",
                                "--group",
                                "g",
                                "--axis",
                                "triangles",
                                "--family",
                                "gen:sphere?tris={n}",
                                "--renderer",
                                "raster:tiled",
                                "--n",
                                "100",
                                "--size",
                                "32x32",
                                "--processes",
                                "2",
                                "--frames",
                                "2",
                                "--warmup",
                                "0",
                                "--until-stable=0.0001",
                                "--stable-budget",
                                "0.001",
                                "--out",
                                dir.path("o")},
                               dir);
  ASSERT_EQ(code, 0) << out;
  const nlohmann::json r =
      merge_result_files({dir.path("o/g_raster_tiled_gen_sphere_tris_100_32x32_spp_1.json")});
  EXPECT_DOUBLE_EQ(r["context"]["rvr_run"]["until_stable_cv"].get<double>(), 1e-6);
  int reps = 0;
  for (const nlohmann::json& e : r["benchmarks"])
    if (e["run_type"] == "iteration") {
      ++reps;
      EXPECT_EQ(e["repetitions"], 2);
    }
  EXPECT_EQ(reps, 2);
}

}  // namespace
}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
// rvr report on results made up with known answers: the crossovers from paired repetitions
// with their intervals, the fitted exponents, the comparison against a baseline, the targets'
// figures, an older file's single entries, and the page as headless Chromium draws it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "app/bench/bench_results.h"
#include "app/bench/child_process.h"
#include "app/bench/repetitions.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

using testing::TempFolder;

// The entries of one configuration of a made-up sweep (its one repetition, and the aggregates
// over it): frame and build in ms, memory in bytes.
std::vector<nlohmann::json> entry(const std::string& group, const std::string& axis,
                                  const std::string& family, const std::string& renderer,
                                  uint64_t n, int width, int height, int spp, double frame_ms,
                                  double build_ms, bool stream = false) {
  const BenchConfig c({group, axis, family, {1, 1, 0}, stream}, renderer, n, width, height, spp);
  const bool ray = renderer.starts_with("raycast:");
  const double mib = 1024.0 * 1024.0;
  const double framebuffers = double(width) * height * spp * 16.0;
  const double geometry = stream ? 0.0 : double(n) * 100.0;
  const double render = (ray ? frame_ms : frame_ms / 2) * 1e-3;
  const nlohmann::json stats = {
      {"seconds",
       {{"load", 0.01},
        {"build", build_ms * 1e-3},
        {"render", render},
        {"shade", 0.0},
        {"write", 0.01}}},
      {"frame_seconds",
       {{"load", {0.0}},
        {"build", {build_ms * 1e-3}},
        {"render", {render}},
        {"shade", {0.0}},
        {"write", {0.0}}}},
      {"counters", nlohmann::json::object()},
      {"memory",
       {{"framebuffers", {{"current_bytes", 0}, {"peak_bytes", int64_t(framebuffers)}}},
        {"total", {{"current_bytes", 0}, {"peak_bytes", int64_t(framebuffers + geometry)}}}}},
      {"triangles", n},
      {"process_baseline_rss_bytes", int64_t(20 * mib)},
      {"render_peak_rss_bytes", int64_t(20 * mib + 1.05 * (framebuffers + geometry))}};
  ChildResult child;
  child.wall_seconds = 0.1;
  const nlohmann::json e = bench_entry(c, stats, child);
  // bench_entry makes a rasterizer's frame its build + render: here build is frame / 2.
  if (!ray) {
    EXPECT_NEAR(e["real_time"].get<double>(), frame_ms / 2 + build_ms, 1e-9);
  }
  std::vector<nlohmann::json> out = {e};
  for (const nlohmann::json& a : aggregate_entries({e})) out.push_back(a);
  return out;
}

// raycast:embree's frame is 10 ms at any N, its build N / 1e4 ms; raster:tiled's frame is
// N / 1e4 ms: the frames cross at N = 1e5, and with the build over one frame never.
nlohmann::json made_up_results() {
  nlohmann::json list = nlohmann::json::array();
  const auto push = [&](const std::vector<nlohmann::json>& entries) {
    for (const nlohmann::json& e : entries) list.push_back(e);
  };
  const std::string sphere = "gen:sphere?tris={n}";
  for (uint64_t n : {1000ull, 10000ull, 1000000ull, 10000000ull}) {
    push(entry("triangles_sphere", "triangles", sphere, "raycast:embree", n, 1920, 1080, 1, 10.0,
               double(n) / 1e4));
    push(entry("triangles_sphere", "triangles", sphere, "raster:tiled", n, 1920, 1080, 1,
               double(n) / 1e4, double(n) / 2e4));
  }
  push(entry("streamed", "triangles", sphere, "raster:tiled", 100000000, 1920, 1080, 1, 1e4, 5e3,
             true));
  const int sizes[][2] = {{256, 256}, {1280, 720}, {3840, 2160}};
  for (const auto& s : sizes) {
    const double pixels = double(s[0]) * s[1];
    push(entry("resolution", "pixels", sphere, "raycast:embree", 100000, s[0], s[1], 1,
               pixels / 2e5, 10.0));
    push(entry("resolution", "pixels", sphere, "raster:tiled", 100000, s[0], s[1], 1,
               2.0 + pixels / 1e6, 1.0));
  }
  for (int spp : {1, 4, 16})
    for (const char* r : {"raycast:embree", "raster:tiled"})
      push(entry("samples", "spp", sphere, r, 100000, 640, 480, spp, 3.0 * spp, 1.0));
  for (uint64_t layers : {1ull, 4ull, 16ull, 64ull})
    for (const char* r : {"raycast:embree", "raster:tiled+deferred"})
      push(entry("depth", "layers", "gen:stack?layers={n}&tris=4096", r, layers, 640, 480, 1,
                 std::string(r).starts_with("raycast") ? 2.0 : 1.0 * layers, 0.0));
  return results_document({{"rvr_build", {{"id", "made-up"}}}, {"host_name", "test"}}, list);
}

// Runs `rvr report` with these arguments into DIR/NAME; returns its exit code.
int report(const TempFolder& dir, const std::string& name, std::vector<std::string> args,
           std::string& output) {
  std::vector<std::string> command = {RVR_BINARY, "report", "--out", dir.path(name)};
  command.insert(command.end(), args.begin(), args.end());
  const std::string log = dir.path(name + ".log");
  const ChildResult r = run_child(command, log, 600.0);
  output += testing::read_file(log) + testing::read_file(dir.path(name + "/make_report.log"));
  return r.exit_code;
}

// Writes one of tests/report/report_fixtures.py's synthetic results into DIR/NAME.json.
std::string fixture(const TempFolder& dir, const std::string& scenario) {
  const std::string path = dir.path(scenario + ".json");
  const ChildResult r =
      run_child({"/usr/bin/python3",
                 std::string(RVR_SOURCE_DIR) + "/tests/report/report_fixtures.py", scenario, path},
                dir.path(scenario + ".log"), 120.0);
  EXPECT_EQ(r.exit_code, 0) << testing::read_file(dir.path(scenario + ".log"));
  return path;
}

// Two reports for every test here (matplotlib takes seconds to start): the made-up results
// above, as rvr's own writer makes them (one entry, one repetition, per configuration), and
// report_fixtures.py's "known" curves (five paired repetitions of four frames each) against
// a baseline whose raster:tiled frames were 0.8x.
class PerfReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempFolder;
    const std::string written = dir_->write("written.json", made_up_results().dump());
    written_exit_ = report(*dir_, "written", {written}, output_);
    const std::string known = fixture(*dir_, "known"), faster = fixture(*dir_, "faster");
    known_exit_ = report(*dir_, "known", {"--baseline", faster, "--", known}, output_);
    written_md_ = testing::read_file(dir_->path("written/report.md"));
    known_md_ = testing::read_file(dir_->path("known/report.md"));
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  void SetUp() override {
    ASSERT_EQ(written_exit_, 0) << output_;
    ASSERT_EQ(known_exit_, 0) << output_;
  }
  static nlohmann::json derived(const std::string& name) {
    return nlohmann::json::parse(testing::read_file(dir_->path(name + "/report.json")));
  }
  static TempFolder* dir_;
  static int written_exit_, known_exit_;
  static std::string output_, written_md_, known_md_;
};
TempFolder* PerfReport::dir_ = nullptr;
int PerfReport::written_exit_ = -1;
int PerfReport::known_exit_ = -1;
std::string PerfReport::output_, PerfReport::written_md_, PerfReport::known_md_;

// The row of a Markdown table whose cells start with these.
std::string row(const std::string& md, const std::string& start) {
  const size_t at = md.find("| " + start);
  return at == std::string::npos ? "" : md.substr(at, md.find('\n', at) - at);
}

// report.json's record of a derived figure: the first of `list` whose fields match.
nlohmann::json record(const nlohmann::json& list, const nlohmann::json& match) {
  for (const nlohmann::json& r : list) {
    bool all = true;
    for (const auto& [key, value] : match.items())
      all = all && r.value(key, nlohmann::json()) == value;
    if (all) return r;
  }
  return nullptr;
}

TEST_F(PerfReport, FindsKnownCrossoversFromPairedRepetitionsWithTheirIntervals) {
  const nlohmann::json j = derived("known");
  // raycast:embree's 10 ms against raster:tiled's N / 1e4 ms: equal at N = 1e5.
  const nlohmann::json frame =
      record(j["crossovers"], {{"scene", "sphere"}, {"criterion", "frame"}});
  ASSERT_TRUE(frame.is_object()) << j.dump(1);
  EXPECT_TRUE(frame["resolved"].get<bool>()) << frame;
  EXPECT_LE(frame["lo"].get<double>(), 1e5) << frame;
  EXPECT_GE(frame["hi"].get<double>(), 1e5) << frame;
  EXPECT_EQ(frame["order"], "raster:tiled below, raycast:embree above");
  // With the build over one frame, embree costs 10 + N/1e4 against N/1e4: never faster.
  const nlohmann::json once =
      record(j["crossovers"], {{"scene", "sphere"}, {"criterion", "frame + build/1"}});
  EXPECT_TRUE(once["value"].is_null()) << once;
  EXPECT_EQ(once["order"], "raster:tiled faster throughout");
  // The table prints the figure with its interval, rounded to it.
  const std::string cells = row(known_md_, "sphere | frame |");
  EXPECT_TRUE(
      std::regex_search(cells, std::regex("\\| [0-9.]+e[45] \\[[0-9.]+e[45], [0-9.]+e[45]\\] \\|")))
      << cells;
  // raster:tiled's frame grows as N^1: its interval holds 1, from all four points.
  const nlohmann::json tiled =
      record(j["exponents"], {{"plot", "frame vs N (sphere)"}, {"line", "raster:tiled sphere"}});
  EXPECT_LE(tiled["lo"].get<double>(), 1.0) << tiled;
  EXPECT_GE(tiled["hi"].get<double>(), 1.0) << tiled;
  EXPECT_EQ(tiled["points"], 4);
  // The seed every interval came from is recorded.
  EXPECT_EQ(j["seed"], 28);
}

TEST_F(PerfReport, ComparesEachConfigurationWithTheBaseline) {
  const nlohmann::json b = derived("known")["baseline"];
  ASSERT_TRUE(b.is_object());
  EXPECT_EQ(b["configurations"].size(), 29u);
  // The baseline's raster:tiled frames were 0.8x: new / old is 1.25 for each of them.
  const std::string tiled = "triangles_sphere/raster:tiled/gen:sphere?tris=1000000/1920x1080/spp:1";
  bool listed = false;
  for (const nlohmann::json& name : b["regressions"]) listed = listed || name == tiled;
  EXPECT_TRUE(listed) << b["regressions"];
  for (const nlohmann::json& name : b["improvements"])
    EXPECT_EQ(name.get<std::string>().find("raycast:embree"), std::string::npos) << name;
  EXPECT_NE(known_md_.find("## Against the baseline"), std::string::npos);
}

TEST_F(PerfReport, ShowsThePlotsInReportMdAsFilesBesideIt) {
  const std::regex image("!\\[[^\\]]*\\]\\((plot_[^)]+\\.svg)\\)");
  int images = 0;
  for (auto it = std::sregex_iterator(known_md_.begin(), known_md_.end(), image);
       it != std::sregex_iterator(); ++it, ++images)
    EXPECT_TRUE(std::filesystem::file_size(dir_->path("known/" + (*it)[1].str())) > 1000)
        << (*it)[1];
  EXPECT_EQ(images, 7);
  EXPECT_TRUE(std::filesystem::exists(dir_->path("known/samples.csv")));
}

TEST_F(PerfReport, ReadsOneEntryPerConfigurationAsOneRepetitionWithoutAnInterval) {
  const nlohmann::json j = derived("written");
  // The same crossover from rvr's own writer's entries: the log-log interpolation of exact
  // curves puts it at 1e5, but one repetition per point gives no interval.
  const nlohmann::json frame =
      record(j["crossovers"], {{"scene", "sphere"}, {"criterion", "frame"}});
  ASSERT_TRUE(frame.is_object()) << j.dump(1);
  EXPECT_NEAR(frame["value"].get<double>(), 1e5, 1.0);
  EXPECT_FALSE(frame["resolved"].get<bool>());
  EXPECT_NE(row(written_md_, "sphere | frame |").find("one repetition per point"),
            std::string::npos)
      << written_md_;
  // The streamed 1e8 target: 1.05 x (framebuffers) above baseline, well within 32 MiB.
  EXPECT_NE(row(written_md_, "raster streaming 1e8").find("| met |"), std::string::npos)
      << written_md_;
  EXPECT_NE(row(written_md_, "raster:tiled <= 0.45x llvmpipe_app | bunny").find("no data"),
            std::string::npos)
      << written_md_;
  // The resolution at which the order flips: embree's pixels/2e5 ms against tiled's
  // 2 + pixels/2e6, equal at 4.4e5 pixels, between the measured 256x256 and 1280x720.
  const nlohmann::json flip = j["flips"][0];
  EXPECT_EQ(flip["bracket"], nlohmann::json({65536, 921600})) << flip;
  EXPECT_EQ(flip["order"], "raycast:embree below, raster:tiled above");
}

TEST_F(PerfReport, ThePageLoadsInHeadlessChromiumWithEveryPlotDrawn) {
  const char* chromium = "/usr/bin/chromium";
  if (!std::filesystem::exists(chromium))
    GTEST_SKIP() << "no " << chromium << ": scripts/setup.sh installs Debian's chromium";
  const TempFolder& dir = *dir_;
  const std::string page = dir.path("known/report.html");
  const std::string html = testing::read_file(page);
  // Self-contained: nothing fetched from elsewhere (an SVG's <use> points within the page).
  EXPECT_FALSE(std::regex_search(html, std::regex("(src|href)\\s*=\\s*[\"'](?!#)")));
  const std::string dom = dir.path("dom.html");
  const ChildResult r = run_child(
      {"/bin/sh", "-c",
       std::string(chromium) +
           " --headless --no-sandbox --disable-gpu --virtual-time-budget=10000 --dump-dom "
           "file://" +
           page + " > " + dom + " 2> " + dir.path("chromium.log")},
      dir.path("sh.log"), 120.0);
  ASSERT_EQ(r.exit_code, 0) << testing::read_file(dir.path("chromium.log"));
  const std::string text = testing::read_file(dom);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m,
                                std::regex("data-figures=\"(\\d+)\" data-drawn=\"(\\d+)\" "
                                           "data-errors=\"(\\d+)\"")))
      << text.substr(0, 2000) << testing::read_file(dir.path("chromium.log"));
  // Frame time against N (one family), pixels, spp and layers; memory against N and pixels;
  // the ledger by category.
  EXPECT_EQ(m[1], "7");
  EXPECT_EQ(m[2], m[1]) << "every plot drawn";
  EXPECT_EQ(m[3], "0") << "no script errors";
}

}  // namespace
}  // namespace rvr

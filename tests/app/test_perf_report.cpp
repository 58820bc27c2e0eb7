// SPDX-License-Identifier: Apache-2.0
// rvr report on results made up with known answers: the crossover the bisection finds, the
// fitted exponents, the targets' figures, and the page as headless Chromium draws it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "app/bench/bench_results.h"
#include "app/bench/child_process.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

using testing::TempFolder;

// An entry of a made-up sweep: frame and build in ms, memory in bytes.
nlohmann::json entry(const std::string& group, const std::string& axis, const std::string& family,
                     const std::string& renderer, uint64_t n, int width, int height, int spp,
                     double frame_ms, double build_ms, bool stream = false) {
  const BenchConfig c({group, axis, family, 1, stream}, renderer, n, width, height, spp);
  const bool ray = renderer.starts_with("raycast:");
  const double mib = 1024.0 * 1024.0;
  const double framebuffers = double(width) * height * spp * 16.0;
  const double geometry = stream ? 0.0 : double(n) * 100.0;
  const nlohmann::json stats = {
      {"seconds",
       {{"load", 0.01},
        {"build", build_ms * 1e-3},
        {"render", (ray ? frame_ms : frame_ms / 2) * 1e-3},
        {"shade", 0.0},
        {"write", 0.01}}},
      {"counters", nlohmann::json::object()},
      {"memory",
       {{"framebuffers", {{"current_bytes", 0}, {"peak_bytes", int64_t(framebuffers)}}},
        {"total", {{"current_bytes", 0}, {"peak_bytes", int64_t(framebuffers + geometry)}}}}},
      {"triangles", n},
      {"process_baseline_rss_bytes", int64_t(20 * mib)},
      {"render_peak_rss_bytes", int64_t(20 * mib + 1.05 * (framebuffers + geometry))}};
  ChildResult child;
  child.wall_seconds = 0.1;
  nlohmann::json e = bench_entry(c, stats, child);
  // bench_entry makes a rasterizer's frame its build + render: here build is frame / 2.
  if (!ray) {
    EXPECT_NEAR(e["real_time"].get<double>(), frame_ms / 2 + build_ms, 1e-9);
  }
  return e;
}

// raycast:embree's frame is 10 ms at any N, its build N / 1e4 ms; raster:tiled's frame is
// N / 1e4 ms: the frames cross at N = 1e5, and with the build over one frame never.
nlohmann::json made_up_results() {
  nlohmann::json list = nlohmann::json::array();
  const std::string sphere = "gen:sphere?tris={n}";
  for (uint64_t n : {1000ull, 10000ull, 1000000ull, 10000000ull}) {
    list.push_back(entry("triangles_sphere", "triangles", sphere, "raycast:embree", n, 1920, 1080,
                         1, 10.0, double(n) / 1e4));
    list.push_back(entry("triangles_sphere", "triangles", sphere, "raster:tiled", n, 1920, 1080, 1,
                         double(n) / 1e4, double(n) / 2e4));
  }
  list.push_back(entry("streamed", "triangles", sphere, "raster:tiled", 100000000, 1920, 1080, 1,
                       1e4, 5e3, true));
  const int sizes[][2] = {{256, 256}, {1280, 720}, {3840, 2160}};
  for (const auto& s : sizes) {
    const double pixels = double(s[0]) * s[1];
    list.push_back(entry("resolution", "pixels", sphere, "raycast:embree", 100000, s[0], s[1], 1,
                         pixels / 2e5, 10.0));
    list.push_back(entry("resolution", "pixels", sphere, "raster:tiled", 100000, s[0], s[1], 1,
                         2.0 + pixels / 1e6, 1.0));
  }
  for (int spp : {1, 4, 16})
    for (const char* r : {"raycast:embree", "raster:tiled"})
      list.push_back(entry("samples", "spp", sphere, r, 100000, 640, 480, spp, 3.0 * spp, 1.0));
  for (uint64_t layers : {1ull, 4ull, 16ull, 64ull})
    for (const char* r : {"raycast:embree", "raster:tiled+deferred"})
      list.push_back(entry("depth", "layers", "gen:stack?layers={n}&tris=4096", r, layers, 640, 480,
                           1, std::string(r).starts_with("raycast") ? 2.0 : 1.0 * layers, 0.0));
  return results_document({{"rvr_build", {{"id", "made-up"}}}, {"host_name", "test"}}, list);
}

// One report of the made-up results for every test here (matplotlib takes seconds to start).
class PerfReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempFolder;
    const std::string results = dir_->write("results.json", made_up_results().dump());
    const std::string log = dir_->path("report.log");
    const ChildResult r =
        run_child({RVR_BINARY, "report", results, "--out", dir_->path("report")}, log, 300.0);
    exit_code_ = r.exit_code;
    output_ = testing::read_file(log) + testing::read_file(dir_->path("report/make_report.log"));
    md_ = testing::read_file(dir_->path("report/report.md"));
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  void SetUp() override { ASSERT_EQ(exit_code_, 0) << output_; }
  static TempFolder* dir_;
  static int exit_code_;
  static std::string output_, md_;
};
TempFolder* PerfReport::dir_ = nullptr;
int PerfReport::exit_code_ = -1;
std::string PerfReport::output_, PerfReport::md_;

// The row of a Markdown table whose cells start with these.
std::string row(const std::string& md, const std::string& start) {
  const size_t at = md.find("| " + start);
  return at == std::string::npos ? "" : md.substr(at, md.find('\n', at) - at);
}

TEST_F(PerfReport, FindsTheCrossoverAndTheExponentsOfKnownCurves) {
  const std::string& md = md_;
  ASSERT_FALSE(md.empty());
  // The frames cross at 1e5 (bisection on the log-log interpolation, 3 significant digits).
  const std::string frame = row(md, "sphere | frame |");
  EXPECT_NE(frame.find("| 1e+05 |"), std::string::npos) << frame;
  EXPECT_NE(frame.find("raster:tiled below, raycast:embree above"), std::string::npos) << frame;
  // With the build over one frame, embree costs 10 + N/1e4 against N/1e4: never faster.
  const std::string amortised = row(md, "sphere | frame + build/1 |");
  EXPECT_NE(amortised.find("raster:tiled throughout"), std::string::npos) << amortised;
  // Over 100 frames: 10 + N/1e6 = N/1e4 at N = 1e7/99, about 1.01e5.
  const std::string hundred = row(md, "sphere | frame + build/100 |");
  EXPECT_NE(hundred.find("| 1.01e+05 |"), std::string::npos) << hundred;
  // raster:tiled's frame (N/2e4 + N/2e4) grows as N^1, on all four points.
  const std::string fit = row(md, "frame vs N (sphere) | raster:tiled |");
  EXPECT_NE(fit.find("| 1.00 | [1e+03, 1e+07] | 4 of 4 |"), std::string::npos) << fit;
  // The depth plot: deferred tiled grows as layers^1, embree is flat.
  EXPECT_NE(
      row(md, "frame time against depth complexity | raster:tiled+deferred |").find("| 1.00 |"),
      std::string::npos)
      << md;
  // The streamed 1e8 target: 1.05 x (framebuffers) above baseline, well within 32 MiB.
  EXPECT_NE(row(md, "raster streaming 1e8").find("| met |"), std::string::npos) << md;
  EXPECT_NE(row(md, "raster:tiled <= 0.5x llvmpipe_app | bunny").find("no data"), std::string::npos)
      << md;
  // The resolution at which the order flips: embree's pixels/2e5 ms against tiled's
  // 2 + pixels/2e6, equal at 4.4e5 pixels, between the measured 1280x720 and 256x256.
  const std::string flip = row(md, "gen:sphere?tris=100000 |");
  EXPECT_NE(flip.find("| [6.55e+04, 9.22e+05] | raycast:embree below, raster:tiled above |"),
            std::string::npos)
      << flip;
}

TEST_F(PerfReport, ThePageLoadsInHeadlessChromiumWithEveryPlotDrawn) {
  const char* chromium = "/usr/bin/chromium";
  if (!std::filesystem::exists(chromium))
    GTEST_SKIP() << "no " << chromium << ": scripts/setup.sh installs Debian's chromium";
  const TempFolder& dir = *dir_;
  const std::string page = dir.path("report/report.html");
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
  // Frame time against N (one family), pixels, spp and layers; memory against N and pixels.
  EXPECT_EQ(m[1], "6");
  EXPECT_EQ(m[2], m[1]) << "every plot drawn";
  EXPECT_EQ(m[3], "0") << "no script errors";
}

}  // namespace
}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
// Progress on a terminal: the display's lines, driven by an injected clock and "terminal"
// flag; what each renderer counts; and the rvr binary in a pipe, where it stays quiet unless
// --progress asks, with the display's delay set through RVR_PROGRESS_DELAY_MS so that what
// it shows does not depend on the machine's speed.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <thread>

#include "app/cli/progress_line.h"
#include "app/cli/render_progress_display.h"
#include "app/cli/renderers.h"
#include "common/render/render_progress.h"
#include "common/scene/scene_loader.h"
#include "tests/common/run_rvr.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

const std::string kRedraw = "\r\033[K";

size_t count_of(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(ProgressLine, ShowsOnlyOnATerminalOutsideCi) {
  EXPECT_TRUE(show_progress(ProgressMode::Auto, true, nullptr));
  EXPECT_TRUE(show_progress(ProgressMode::Auto, true, ""));
  EXPECT_TRUE(show_progress(ProgressMode::Auto, true, "false"));
  EXPECT_FALSE(show_progress(ProgressMode::Auto, true, "true"));
  EXPECT_FALSE(show_progress(ProgressMode::Auto, true, "1"));
  EXPECT_FALSE(show_progress(ProgressMode::Auto, false, nullptr));  // a pipe, a log
  EXPECT_TRUE(show_progress(ProgressMode::Always, false, "true"));  // --progress
  EXPECT_FALSE(show_progress(ProgressMode::Never, true, nullptr));  // --no-progress
}

TEST(ProgressLine, RedrawsInPlaceAndClearsOnlyWhatItDrew) {
  std::ostringstream out;
  ProgressLine line(out);
  line.clear();
  EXPECT_EQ(out.str(), "") << "nothing drawn, nothing to clear";
  line.draw("one");
  line.draw("two");
  line.clear();
  EXPECT_EQ(out.str(), kRedraw + "one" + kRedraw + "two" + kRedraw);
  EXPECT_EQ(ProgressLine::bar(0.5, 4), "[##..]");
  EXPECT_EQ(ProgressLine::bar(2.0, 4), "[####]");
  EXPECT_EQ(ProgressLine::duration(3725), "1h02m");
}

// A display writing into a string, on a clock the test sets.
struct Watched {
  explicit Watched(bool enabled = true)
      : display(
            out, enabled, [this] { return now; }, ProgressTiming()) {}
  std::string text() const { return out.str(); }
  double now = 0;
  std::ostringstream out;
  RenderProgressDisplay display;
};

TEST(RenderProgressDisplay, SaysNothingInTheFirstSecond) {
  Watched w;
  w.display.begin_stage("", 1);
  w.display.counter()->begin(ProgressUnit::Tiles, 100);
  w.display.counter()->add(0, 60);
  for (int tenth = 0; tenth < 10; ++tenth) {
    w.now = 0.099 * tenth;
    w.display.update();
  }
  w.display.frame_done();
  w.display.end_stage();
  EXPECT_EQ(w.text(), "") << "a short run prints nothing extra";
}

TEST(RenderProgressDisplay, CountsFramesAndTilesWithTheTimeLeft) {
  Watched w;
  w.display.begin_stage("", 4);
  RenderProgress& counter = *w.display.counter();
  counter.begin(ProgressUnit::Tiles, 100);
  counter.add(0, 30);
  counter.add(5, 20);  // another worker's
  w.now = 1.0;
  w.display.update();
  // Half of the first of four frames in 1 s: 1/8 of the work, 7 s to come.
  EXPECT_EQ(w.text(),
            kRedraw + "[###.....................] frame 1/4, tiles 50/100, 1s, about 7s left");

  w.now = 1.05;
  w.display.update();
  EXPECT_EQ(count_of(w.text(), kRedraw), 1u) << "at most ten lines a second";

  counter.add(0, 50);
  w.now = 2.0;
  w.display.frame_done();  // draws: the interval has passed
  EXPECT_NE(w.text().rfind("] frame 2/4, 2s, about 6s left"), std::string::npos) << w.text();

  w.display.end_stage();
  const std::string text = w.text();
  EXPECT_EQ(text.substr(text.size() - kRedraw.size()), kRedraw) << "the line is cleared";
  EXPECT_EQ(text.find('\n'), std::string::npos) << "redrawn in place";
  w.now = 3.0;
  w.display.update();
  EXPECT_EQ(w.text(), text) << "no stage, no line";
}

TEST(RenderProgressDisplay, NamesTheStageAndCountsTrianglesOfAnUnknownTotal) {
  Watched w;
  w.display.begin_stage("raster:tiled 2/3", 1);
  w.display.counter()->begin(ProgressUnit::Triangles, 0);
  w.display.counter()->add(0, 65536 * 50);
  EXPECT_EQ(w.display.text(1.5), "raster:tiled 2/3 [........................] triangles 3.28M, 2s");
  w.display.counter()->begin(ProgressUnit::Triangles, 100000000);
  w.display.counter()->add(0, 25000000);
  EXPECT_EQ(w.display.text(1.5),
            "raster:tiled 2/3 [######..................] triangles 25.0M/100M, 2s, about 5s left");
}

TEST(RenderProgressDisplay, ShowsAStageWithoutFramesByItsLabelAndTime) {
  Watched w;
  w.display.begin_stage(kLoadingStage, 0);
  w.now = 3.2;
  w.display.update();
  EXPECT_EQ(w.text(), kRedraw + "loading the scene, 3s");
}

TEST(RenderProgressDisplay, ClearsItsLineOnTheWayOutOfAnError) {
  std::ostringstream out;
  double now = 0;
  auto display = std::make_unique<RenderProgressDisplay>(
      out, true, [&] { return now; }, ProgressTiming());
  display->begin_stage("", 1);
  now = 2;
  display->update();
  ASSERT_EQ(count_of(out.str(), kRedraw), 1u);
  display.reset();  // as when a render throws: the error's line starts on a clean line
  EXPECT_EQ(count_of(out.str(), kRedraw), 2u);
  EXPECT_TRUE(out.str().ends_with(kRedraw)) << out.str();
}

TEST(RenderProgressDisplay, DisabledShowsAndCountsNothing) {
  Watched w(false);
  EXPECT_EQ(w.display.counter(), nullptr) << "the renderers count nothing";
  w.display.begin_stage("", 3);
  w.now = 5;
  w.display.update();
  w.display.frame_done();
  w.display.end_stage();
  EXPECT_EQ(w.text(), "");
}

TEST(ProgressTicker, RedrawsWhileTheRendererWorks) {
  std::ostringstream out;
  std::atomic<int> reads{0};
  RenderProgressDisplay display(
      out, true,
      [&] {
        ++reads;
        return double(reads.load());  // a second per look: every update is due
      },
      ProgressTiming{0.0, 0.0});
  display.begin_stage("", 1);
  {
    const ProgressTicker ticker(display, 0.001);
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (reads < 5 && std::chrono::steady_clock::now() < give_up)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }  // the ticker has stopped: the stream is ours again
  EXPECT_GE(count_of(out.str(), kRedraw), 2u) << out.str();
}

// Every renderer counts its frame's units up to their total: tiles for a ray caster (per tile
// of its frame), triangles for a rasterizer (per batch), nothing for the OpenGL witness.
TEST(RenderProgress, EveryRendererCountsItsFrameToTheTotal) {
  const Scene scene = load_scene("gen:sphere?tris=2000");
  const RendererRegistry registry = all_renderers();
  for (const std::string& name : registry.names()) {
    for (int threads : {1, 2}) {
      RenderProgress progress;
      RenderSettings settings;
      settings.width = 100;
      settings.height = 60;
      settings.threads = threads;
      settings.progress = &progress;
      Stats stats;
      registry.create(name)->render(scene, settings, stats);
      const RenderProgress::Snapshot s = progress.snapshot();
      SCOPED_TRACE(name + " threads " + std::to_string(threads));
      if (name.starts_with("gl:")) {
        EXPECT_EQ(s.unit, ProgressUnit::None);
        continue;
      }
      if (name.starts_with("raycast:")) {
        EXPECT_EQ(s.unit, ProgressUnit::Tiles);
        if (name != "raycast:embree") {
          EXPECT_EQ(s.total, 13u * 8u);  // 8x8 tiles
        }
      } else {
        EXPECT_EQ(s.unit, ProgressUnit::Triangles);
        EXPECT_EQ(s.total, scene.mesh.triangle_count());
      }
      EXPECT_GT(s.total, 0u);
      EXPECT_EQ(s.done, s.total);
    }
  }
}

TEST(RenderProgress, AStreamCountsItsTrianglesBatchByBatch) {
  StreamedScene streamed = open_scene_stream("gen:sphere?tris=200000");
  RenderProgress progress;
  RenderSettings settings;
  settings.width = 64;
  settings.height = 48;
  settings.progress = &progress;
  Stats stats;
  all_renderers()
      .create("raster:tiled")
      ->render_stream(streamed.environment, *streamed.triangles, settings, stats);
  const RenderProgress::Snapshot s = progress.snapshot();
  EXPECT_EQ(s.unit, ProgressUnit::Triangles);
  EXPECT_EQ(s.total, streamed.triangles->size_hint());
  EXPECT_EQ(s.done, stats.count(counter::kTrianglesIn));
  EXPECT_GE(s.done, 200000u);
}

TEST(ProgressTiming, TheEnvironmentSetsTheDelayInMilliseconds) {
  const char* kName = "RVR_PROGRESS_DELAY_MS";
  const std::string saved = std::getenv(kName) ? std::getenv(kName) : "";
  const bool had = std::getenv(kName) != nullptr;
  ::unsetenv(kName);
  EXPECT_EQ(ProgressTiming::from_environment().delay, 1.0) << "the default";
  ::setenv(kName, "0", 1);
  EXPECT_EQ(ProgressTiming::from_environment().delay, 0.0);
  ::setenv(kName, "250", 1);
  EXPECT_EQ(ProgressTiming::from_environment().delay, 0.25);
  EXPECT_EQ(ProgressTiming::from_environment().interval, ProgressTiming().interval);
  for (const char* ignored : {"", "-5", "soon", "10ms"}) {
    ::setenv(kName, ignored, 1);
    EXPECT_EQ(ProgressTiming::from_environment().delay, 1.0) << "'" << ignored << "'";
  }
  if (had)
    ::setenv(kName, saved.c_str(), 1);
  else
    ::unsetenv(kName);
}

// The binary in a pipe, as CI and scripts run it (run_rvr reads its output through one).
using testing::CommandResult;
using testing::TempFolder;
CommandResult run(const std::string& arguments) { return testing::run_rvr(RVR_BINARY, arguments); }
// The same with the display's delay 0: its line, when shown, comes at the first frame.
CommandResult run_without_delay(const std::string& arguments) {
  return testing::run_rvr(std::string("RVR_PROGRESS_DELAY_MS=0 ") + RVR_BINARY, arguments);
}

// A render of several frames: the line is redrawn after each.
const std::string kRender =
    "render 'gen:sphere?tris=1000' --renderer raycast:brute --size 48x36 --threads 1 "
    "--repeat 12 ";

TEST(ProgressOnTheCommandLine, APipedRunPrintsNothingExtra) {
  TempFolder dir;
  // Not even with no delay: a pipe is not a terminal.
  const CommandResult quiet = run_without_delay(kRender + "--out " + dir.path("a.png"));
  ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find('\r'), std::string::npos) << quiet.output;
  EXPECT_EQ(quiet.output.find('\033'), std::string::npos) << quiet.output;
  EXPECT_EQ(count_of(quiet.output, "\n"), 2u) << "the summary and the file written";

  // The same with --progress, which shows it even in a pipe: the test can tell.
  const CommandResult forced =
      run_without_delay(kRender + "--out " + dir.path("b.png") + " --progress");
  ASSERT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_EQ(forced.output.find(kRedraw), 0u) << "progress first, on stderr";
  EXPECT_NE(forced.output.find("] frame "), std::string::npos) << forced.output;
  EXPECT_NE(forced.output.find("/12, "), std::string::npos) << forced.output;
  EXPECT_NE(forced.output.find(" left"), std::string::npos) << forced.output;
  // Cleared before the summary: what follows the last redraw is the normal output.
  const std::string after = forced.output.substr(forced.output.rfind(kRedraw) + kRedraw.size());
  EXPECT_TRUE(after.starts_with("raycast:brute: ")) << after;
  EXPECT_EQ(count_of(after, "\n"), 2u) << after;
}

TEST(ProgressOnTheCommandLine, ALongDelayShowsNothingEvenWhenForced) {
  TempFolder dir;
  const CommandResult forced =
      testing::run_rvr(std::string("RVR_PROGRESS_DELAY_MS=3600000 ") + RVR_BINARY,
                       kRender + "--out " + dir.path("d.png") + " --progress");
  ASSERT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_EQ(forced.output.find('\r'), std::string::npos) << forced.output;
  EXPECT_EQ(count_of(forced.output, "\n"), 2u) << forced.output;
}

TEST(ProgressOnTheCommandLine, CompareNamesEachRenderer) {
  TempFolder dir;
  const CommandResult forced = run_without_delay(
      "compare 'gen:sphere?tris=1000' --renderers raycast:brute,raster:bbox --size 64x48 "
      "--threads 1 --progress --out " +
      dir.path("c"));
  ASSERT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_EQ(forced.output.find(kRedraw), 0u) << forced.output;
  EXPECT_NE(forced.output.find("raycast:brute 1/2 ["), std::string::npos) << forced.output;
  EXPECT_NE(forced.output.find("raster:bbox 2/2 ["), std::string::npos) << forced.output;
  EXPECT_NE(forced.output.find("PASS"), std::string::npos) << forced.output;
}

TEST(ProgressOnTheCommandLine, IsForcedOnOrOffNotBoth) {
  EXPECT_EQ(run(kRender + "--progress --no-progress").exit_code, 2);
  for (const char* command : {"render --help", "compare --help"}) {
    const std::string help = run(command).output;
    EXPECT_NE(help.find("--progress"), std::string::npos) << command;
    EXPECT_NE(help.find("--no-progress"), std::string::npos) << command;
  }
}

}  // namespace
}  // namespace rvr

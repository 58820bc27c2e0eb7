// SPDX-License-Identifier: Apache-2.0
// rvr viz memory: what each loop order holds, as bars: the lecture's frame figures, rvr's own
// frame format at the same size, and each renderer's measured memory by ledger category
// beside its process's peak resident set. Each render runs in a child `rvr render --stats`,
// so each peak RSS is that render's alone.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/cli/exit_codes.h"
#include "app/viz/chart.h"
#include "app/viz/font.h"
#include "app/viz/views.h"
#include "common/frame/frame.h"
#include "common/render/memory_estimate.h"
#include "common/render/stats.h"
#include "common/util/error.h"
#include "common/util/output_file.h"

extern char** environ;

namespace rvr::viz {

namespace {

constexpr int kMargin = 10;
constexpr int kLabelWidth = 64 * kCellWidth;
constexpr int kBarHeight = 14;
constexpr int kRowHeight = kBarHeight + 6;
constexpr int kBarSpace = 420;  // pixels for the longest bar
constexpr int kWidth = kMargin * 3 + kLabelWidth + kBarSpace + 10 * kCellWidth;

constexpr std::array<Rgb, kMemoryCategoryCount> kCategoryColors = {{
    {90, 160, 250},   // scene geometry
    {250, 120, 80},   // acceleration structure
    {90, 220, 140},   // framebuffers
    {250, 210, 60},   // bins
    {190, 120, 230},  // scratch
}};
constexpr Rgb kLectureColor{150, 150, 160};
constexpr Rgb kRssColor{230, 230, 230};

// One render's figures, from its child process's --stats.
struct Measured {
  std::array<int64_t, kMemoryCategoryCount> peak{};  // each category's own peak
  int64_t total_peak = 0, rss = 0;
};

Measured measure(const MemoryCommand& c, const std::string& scene, const std::string& renderer,
                 bool stream, const std::filesystem::path& folder) {
  const std::string stats = (folder / "stats.json").string();
  const std::string size = std::to_string(c.width) + "x" + std::to_string(c.height);
  std::vector<std::string> args = {c.rvr,
                                   "render",
                                   scene,
                                   "--renderer",
                                   renderer,
                                   "--size",
                                   size,
                                   "--spp",
                                   std::to_string(c.spp),
                                   "--out",
                                   (folder / "image.png").string(),
                                   "--stats",
                                   stats};
  if (stream) args.emplace_back("--stream");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, c.rvr.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw_input_error("cannot run " + c.rvr + " for " + renderer);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw_input_error(renderer + " failed to render " + scene + " (exit status " +
                      std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(stats));
  Measured m;
  for (int k = 0; k < kMemoryCategoryCount; ++k)
    m.peak[size_t(k)] = j["memory"][std::string(to_string(MemoryCategory(k)))]["peak_bytes"];
  m.total_peak = j["memory"]["total"]["peak_bytes"];
  m.rss = j.value("process_peak_rss_bytes", int64_t(-1));
  return m;
}

// A temporary folder for the children's files, removed with it.
struct ScratchFolder {
  std::filesystem::path path;
  ScratchFolder() {
    path =
        std::filesystem::temp_directory_path() / ("rvr-viz-memory-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

// Rows of labelled horizontal bars, all on one scale.
class BarChart {
 public:
  BarChart(Canvas& canvas, int y, double scale_max) : canvas_(canvas), y_(y), max_(scale_max) {}
  int bar_length(double bytes) const { return int(std::lround(bytes / max_ * kBarSpace)); }
  // One bar of segments (bytes, colour), laid end to end, labelled with `total` (their sum
  // when negative; a ledger's peak total, which is not the sum of its categories' peaks).
  void row(const std::string& label, const std::vector<std::pair<double, Rgb>>& segments,
           double total = -1.0) {
    draw_text(canvas_, kMargin, y_ + 3, label, kWhite);
    int x = kMargin * 2 + kLabelWidth;
    double sum = 0.0;
    for (const auto& [bytes, color] : segments) {
      const int length = std::max(bar_length(bytes), bytes > 0 ? 1 : 0);
      canvas_.fill_rect(x, y_, length, kBarHeight, color);
      x += length;
      sum += bytes;
    }
    draw_text(canvas_, x + 4, y_ + 3, megabytes_decimal(total < 0.0 ? sum : total), kYellow);
    y_ += kRowHeight;
  }
  void heading(const std::string& text) {
    y_ += 4;
    draw_text(canvas_, kMargin, y_, text, kCyan);
    y_ += kCellHeight + 4;
  }
  int y() const { return y_; }

 private:
  Canvas& canvas_;
  int y_;
  double max_;
};

std::vector<std::pair<double, Rgb>> by_category(const Measured& m) {
  std::vector<std::pair<double, Rgb>> segments;
  for (int k = 0; k < kMemoryCategoryCount; ++k)
    segments.emplace_back(double(m.peak[size_t(k)]), kCategoryColors[size_t(k)]);
  return segments;
}

}  // namespace

uint64_t lecture_frame_bytes(int width, int height, int spp) {
  return uint64_t(width) * uint64_t(height) * uint64_t(spp) * (8 + 4);
}

uint64_t rvr_frame_bytes(int width, int height, int spp) {
  return frame_bytes(width, height, spp, false);
}

int run_memory(const MemoryCommand& c, std::ostream& log) {
  check_frame_size(c.width, c.height, c.spp);
  check_output_path(c.out);
  check_image_format(c.out);
  ScratchFolder scratch;

  // Step 1: the measured renders, each in its own process.
  struct Run {
    std::string label;
    Measured m;
  };
  std::vector<Run> runs;
  for (const auto& [renderer, stream] : std::vector<std::pair<std::string, bool>>{
           {"raycast:embree", false}, {"raster:tiled", false}, {"raster:tiled", true}}) {
    if (stream && !c.stream) continue;
    // only an OBJ or a generator streams (common/scene/scene_loader.h); the sweep still runs
    if (stream && !c.scene.starts_with("gen:") && !c.scene.ends_with(".obj")) {
      log << c.scene << " cannot be streamed (only .obj and gen: scenes): no stream row\n";
      continue;
    }
    runs.push_back({renderer + (stream ? " --stream" : ""),
                    measure(c, c.scene, renderer, stream, scratch.path)});
  }
  // With --stream: the same renders as the scene grows.
  const std::array<int, 4> sweep = {1000, 10000, 100000, 300000};
  std::vector<std::pair<Measured, Measured>> grown;
  if (c.stream)
    for (int tris : sweep) {
      const std::string scene = "gen:sphere?tris=" + std::to_string(tris);
      grown.emplace_back(measure(c, scene, "raycast:embree", false, scratch.path),
                         measure(c, scene, "raster:tiled", true, scratch.path));
    }

  // Step 2: one scale for every bar.
  const double lecture = double(lecture_frame_bytes(1920, 1080, 1));
  double most = 4.0 * double(rvr_frame_bytes(1920, 1080, 1));
  for (const Run& r : runs) most = std::max({most, double(r.m.total_peak), double(r.m.rss)});
  for (const auto& [a, b] : grown) most = std::max({most, double(a.rss), double(b.rss)});

  const int rows = 5 + 2 * int(runs.size()) + 2 * int(grown.size());
  Canvas canvas(kWidth, kTitleHeight + 3 * kMargin + rows * kRowHeight + 6 * (kCellHeight + 8) +
                            2 * kCellHeight);
  draw_title(canvas,
             "Memory: " + c.scene + " at " + std::to_string(c.width) + "x" +
                 std::to_string(c.height) + ", " + std::to_string(c.spp) + " spp",
             "bars: each ledger category's peak; labels: the peak of the total; RSS: VmHWM of the "
             "render's process");
  BarChart chart(canvas, kTitleHeight + kMargin, most);
  chart.heading("The lecture's frame: 64-bit colour + 32-bit depth per sample");
  chart.row("lecture: 1920x1080, 1 sample", {{lecture, kLectureColor}});
  chart.row("lecture: 1920x1080, 4x supersampled", {{4.0 * lecture, kLectureColor}});
  chart.heading("rvr's Frame: colour 3 x float32, depth float32, id uint32 (20 B)");
  chart.row("rvr: 1920x1080, 1 sample",
            {{double(rvr_frame_bytes(1920, 1080, 1)), kCategoryColors[2]}});
  chart.row("rvr: 1920x1080, 4 samples",
            {{double(rvr_frame_bytes(1920, 1080, 4)), kCategoryColors[2]}});
  chart.row("rvr: this size and spp",
            {{double(rvr_frame_bytes(c.width, c.height, c.spp)), kCategoryColors[2]}});
  chart.heading("Measured (ledger peaks by category, then the process's peak RSS)");
  for (const Run& r : runs) {
    chart.row(r.label + ": ledger", by_category(r.m), double(r.m.total_peak));
    chart.row(r.label + ": process RSS", {{double(r.m.rss), kRssColor}});
    log << r.label << ": ledger peak " << r.m.total_peak << " bytes, process peak RSS " << r.m.rss
        << " bytes\n";
  }
  if (!grown.empty()) {
    chart.heading("--stream: the scene grows, raster's stream stays flat");
    for (size_t i = 0; i < grown.size(); ++i) {
      const std::string n = short_count(sweep[i]);
      chart.row("gen:sphere " + n + " tris, raycast:embree ledger", by_category(grown[i].first),
                double(grown[i].first.total_peak));
      chart.row("gen:sphere " + n + " tris, raster:tiled --stream ledger",
                by_category(grown[i].second), double(grown[i].second.total_peak));
      log << "gen:sphere?tris=" << sweep[i] << ": raycast:embree " << grown[i].first.total_peak
          << " bytes, raster:tiled --stream " << grown[i].second.total_peak << " bytes\n";
    }
  }
  // the legend
  int x = kMargin, y = chart.y() + kMargin;
  for (int k = 0; k < kMemoryCategoryCount; ++k) {
    canvas.fill_rect(x, y, 10, 10, kCategoryColors[size_t(k)]);
    x = draw_text(canvas, x + 14, y + 1, std::string(to_string(MemoryCategory(k))), kWhite) + 12;
  }
  canvas.fill_rect(x, y, 10, 10, kRssColor);
  draw_text(canvas, x + 14, y + 1, "process RSS", kWhite);
  canvas.write(c.out);
  log << "wrote " << c.out << "\n";
  return kExitSuccess;
}

}  // namespace rvr::viz

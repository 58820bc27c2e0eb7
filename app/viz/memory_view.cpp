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

constexpr int kMargin = 12;
constexpr int kWidth = kSlideWidth;
constexpr int kValueWidth = 90;  // room after the longest bar for its value

constexpr std::array<Rgb, kMemoryCategoryCount> kCategoryColors = {{
    {90, 160, 250},   // scene geometry
    {250, 120, 80},   // acceleration structure
    {90, 220, 140},   // framebuffers
    {250, 210, 60},   // bins
    {190, 120, 230},  // scratch
}};
constexpr Rgb kLectureColor{150, 150, 160};
constexpr Rgb kRssColor{170, 140, 110};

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

// Rows of labelled horizontal bars, all on one scale, under headings: gathered first, so that
// the labels' column is as wide as the widest, then drawn.
class BarChart {
 public:
  explicit BarChart(double scale_max) : max_(scale_max) {}
  // One bar of segments (bytes, colour), laid end to end, labelled with `total` (their sum
  // when negative; a ledger's peak total, which is not the sum of its categories' peaks).
  void row(const std::string& label, const std::vector<std::pair<double, Rgb>>& segments,
           double total = -1.0) {
    double sum = 0.0;
    for (const auto& segment : segments) sum += segment.first;
    entries_.push_back({false, label, segments, total < 0.0 ? sum : total});
  }
  void heading(const std::string& text) { entries_.push_back({true, text, {}, 0.0}); }
  int height() const {
    int h = 0;
    for (const Entry& e : entries_) h += e.heading ? heading_height() : row_height();
    return h;
  }
  // Draws from y down, the labels from x, within `width`.
  void draw(Canvas& canvas, int x, int y, int width) const {
    const Theme& theme = canvas.theme();
    int label_width = 0;
    for (const Entry& e : entries_)
      if (!e.heading) label_width = std::max(label_width, text_width(e.label));
    const int bar_x = x + label_width + kMargin;
    const double bar_space = double(width - (bar_x - x) - kValueWidth);
    const int bar_height = line_height(kBodyText) - 4;
    for (const Entry& e : entries_) {
      if (e.heading) {
        draw_text(canvas, x, y + 6, e.label, theme.accent);
        y += heading_height();
        continue;
      }
      draw_text(canvas, x, y, e.label, theme.text);
      int bx = bar_x;
      for (const auto& [bytes, color] : e.segments) {
        const int length = std::max(int(std::lround(bytes / max_ * bar_space)), bytes > 0 ? 1 : 0);
        canvas.fill_rect(bx, y + 2, length, bar_height, color);
        bx += length;
      }
      draw_text(canvas, bx + 6, y, megabytes_decimal(e.total), theme.emphasis);
      y += row_height();
    }
  }

 private:
  struct Entry {
    bool heading;
    std::string label;
    std::vector<std::pair<double, Rgb>> segments;
    double total;
  };
  static int row_height() { return line_height(kBodyText) + 6; }
  static int heading_height() { return line_height(kBodyText) + 10; }
  std::vector<Entry> entries_;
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
  if (!is_svg_path(c.out)) check_image_format(c.out);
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

  BarChart chart(most);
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
  std::vector<LegendItem> legend = {{kLectureColor, "the lecture's frame"}};
  for (int k = 0; k < kMemoryCategoryCount; ++k)
    legend.push_back({kCategoryColors[size_t(k)], std::string(to_string(MemoryCategory(k)))});
  legend.push_back({kRssColor, "process RSS"});

  // Step 3: the picture, as PNG or (for slides) SVG.
  const int inner = kWidth - 2 * kMargin;
  const int top = title_height() + kMargin;
  Canvas canvas(kWidth, top + chart.height() + kMargin + legend_height(inner, legend) + kMargin,
                *c.style.theme);
  if (is_svg_path(c.out)) canvas.record_shapes();
  draw_title(canvas, "Memory: " + scene_and_size(c.scene, c.width, c.height, c.spp),
             "bars: each ledger category's peak; values: the peak of the total; RSS: VmHWM of "
             "the render's process");
  chart.draw(canvas, kMargin, top, inner);
  draw_legend(canvas, kMargin, top + chart.height() + kMargin, inner, legend);
  c.style.write(canvas, c.out);
  log << "wrote " << c.out << "\n";
  return kExitSuccess;
}

}  // namespace rvr::viz

// SPDX-License-Identifier: Apache-2.0
// rvr viz order: the two loop orders filling one image, side by side, as an animation.
//   ray casting    for each tile, for each pixel: the closest hit. A pixel is final once
//                  cast; the tiles appear one by one (row by row, as one thread casts them).
//   rasterization  for each triangle, for each pixel it covers: the depth test. The colour
//                  and depth buffers are right only after the last triangle; samples that a
//                  nearer triangle overwrites in a frame's step flash red.
// Each side is the renderer's own output: ray casting's final frame revealed tile by tile,
// rasterization rendered with the mesh's first m triangles for each frame's m (the state of
// its buffers after m triangles, whatever order its tiles draw them in). Each raster frame
// counts, per sample, the fragments that passed its depth test (forward shading shades each
// one: the "shaded" cost); every pass after a sample's first is an overwrite, so the count
// since the start is the overdraw, depth_tests_passed less the samples written.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <ostream>

#include "app/cli/exit_codes.h"
#include "app/cli/renderers.h"
#include "app/viz/chart.h"
#include "app/viz/font.h"
#include "app/viz/views.h"
#include "common/image/gif_file.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "common/util/output_file.h"

namespace rvr::viz {

namespace {

constexpr int kMargin = 12;
constexpr int kTile = 16;  // the ray caster's tile, as raycast:embree's
constexpr int kMinimumWidth = 900;

// The scene holding only its first `count` triangles (camera, lights and materials kept).
Scene first_triangles(const Scene& scene, size_t count) {
  Scene part = scene;
  part.mesh.indices.resize(count);
  part.mesh.materials.resize(count);
  return part;
}

// View depth as grey: near light, far dark, nothing black.
struct DepthShades {
  float near = 0.0f, far = 1.0f;
  explicit DepthShades(const Frame& final_frame) {
    near = std::numeric_limits<float>::infinity();
    far = 0.0f;
    for (float d : final_frame.depth)
      if (std::isfinite(d)) {
        near = std::min(near, d);
        far = std::max(far, d);
      }
    if (!(near < far)) far = near + 1.0f;
  }
  Rgb operator()(float d) const {
    if (!std::isfinite(d)) return kBlack;
    const float t = std::clamp((d - near) / (far - near), 0.0f, 1.0f);
    const auto v = uint8_t(std::lround(230.0f - 170.0f * t));
    return {v, v, v};
  }
};

// One panel's pixels, each `scale` x `scale`: colour or depth of a frame, where `shown` says
// so (elsewhere the background: not yet drawn); `flash` in red.
template <class Shown, class Flash>
void draw_buffer(Canvas& canvas, int x0, int y0, int scale, const Frame& frame, bool depth,
                 const DepthShades& shades, Shown&& shown, Flash&& flash) {
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const size_t i = frame.index(x, y);
      Rgb c = canvas.theme().background;
      if (flash(i))
        c = kRed;
      else if (shown(x, y))
        c = depth ? shades(frame.depth[i]) : to_display(frame.color[i]);
      canvas.fill_rect(x0 + x * scale, y0 + y * scale, scale, scale, c);
    }
}

// What the colours mean, below the panels.
std::vector<LegendItem> order_legend(const Theme& theme) {
  return {{kRed, "overwritten: a nearer triangle replaced the sample"},
          {kYellow, "the tile being cast", LegendItem::Mark::Outline},
          {theme.background, "not yet drawn"},
          {{230, 230, 230}, "depth: near"},
          {{60, 60, 60}, "far"},
          {kBlack, "no surface"}};
}
int legend_width(int view_width) { return view_width - 2 * kMargin; }

// The colours the GIF's palette keeps exactly: the legend's, in the theme in use, and the
// theme's own (background, title band, text).
std::vector<glm::u8vec3> kept_colors(const Theme& theme) {
  std::vector<Rgb> colors{theme.background, theme.band, theme.text, theme.muted, theme.emphasis};
  for (const LegendItem& item : order_legend(theme)) colors.push_back(item.color);
  std::vector<glm::u8vec3> kept;
  for (const Rgb k : colors) kept.emplace_back(k.r, k.g, k.b);
  return kept;
}

// A column of panels: as wide as its images, or as its widest caption.
constexpr const char* kCaptions[2][2] = {{"ray casting: colour", "ray casting: depth"},
                                         {"rasterization: colour", "rasterization: z-buffer"}};
int column_width(int width, int scale, int column) {
  return std::max(
      {width * scale, text_width(kCaptions[column][0]), text_width(kCaptions[column][1])});
}

// A GIF delay in centiseconds.
int centiseconds(double seconds) { return int(std::lround(seconds * 100.0)); }

}  // namespace

std::vector<uint32_t> overwrites_per_sample(const Frame& frame) {
  std::vector<uint32_t> overwrites(frame.cost.size());
  for (size_t i = 0; i < frame.cost.size(); ++i)
    overwrites[i] = frame.cost[i] > 1 ? frame.cost[i] - 1 : 0;
  return overwrites;
}

std::string order_frame_path(const std::string& animation, int frame) {
  std::filesystem::path p(animation);
  char suffix[16];
  std::snprintf(suffix, sizeof suffix, "_%03d.png", frame);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

int order_view_width(int width, int scale) {
  return std::max(column_width(width, scale, 0) + column_width(width, scale, 1) + 3 * kMargin,
                  kMinimumWidth);
}
int order_view_height(int height, int scale) {
  const int width = order_view_width(1, 1);  // the narrowest: the legend at its tallest
  return title_height() + 2 * (label_height() + height * scale) + 4 * kMargin +
         legend_height(legend_width(width), order_legend(dark_theme()));
}

void check_order_command(const OrderCommand& c) {
  if (c.frames < kMinOrderFrames || c.frames > kMaxOrderFrames)
    throw_input_error("--frames must be " + std::to_string(kMinOrderFrames) + " to " +
                      std::to_string(kMaxOrderFrames) + ", got " + std::to_string(c.frames));
  if (c.width > kMaxOrderSide || c.height > kMaxOrderSide)
    throw_input_error("--size: at most " + std::to_string(kMaxOrderSide) + "x" +
                      std::to_string(kMaxOrderSide) + " for an animation, got " +
                      std::to_string(c.width) + "x" + std::to_string(c.height));
}

int run_order(const OrderCommand& c, std::ostream& log) {
  check_order_command(c);
  std::vector<std::string> outputs{c.out};
  for (int i = 0; i < c.frames; ++i) outputs.push_back(order_frame_path(c.out, i));
  if (!(c.delay >= kMinOrderDelay && c.delay <= kMaxOrderDelay))
    throw UsageError("--delay must be " + short_count(kMinOrderDelay) + " to " +
                     short_count(kMaxOrderDelay) + " seconds, got " + short_count(c.delay));
  if (!(c.hold >= kMinOrderDelay && c.hold <= kMaxOrderHold))
    throw UsageError("--hold must be " + short_count(kMinOrderDelay) + " to " +
                     short_count(kMaxOrderHold) + " seconds, got " + short_count(c.hold));
  check_output_paths(outputs);
  const RendererRegistry registry = all_renderers();
  const auto raycaster = registry.create(c.raycaster), rasterizer = registry.create(c.rasterizer);
  const Scene scene = load_scene(c.scene);
  RenderSettings settings;
  settings.width = c.width;
  settings.height = c.height;
  settings.shading = scene.shading;
  check_render_settings(settings);
  RenderSettings raster_settings = settings;  // forward, counting each sample's writes
  raster_settings.deferred = false;
  raster_settings.collect_cost = true;
  raster_settings.cost_measure = CostMeasure::Shaded;

  // Step 1: ray casting's frame, final pixel by pixel; rasterization's, to find the depths.
  Stats stats;
  const Frame cast = raycaster->render(scene, settings, stats);
  const DepthShades shades(cast);
  const int tiles_x = (c.width + kTile - 1) / kTile, tiles_y = (c.height + kTile - 1) / kTile;
  const int tiles = tiles_x * tiles_y;
  const size_t triangles = scene.mesh.triangle_count();

  // Step 2: frame by frame, both loops the same fraction of the way.
  const int scale = view_scale(c.style.scale, 2 * c.width, 3 * kMargin);
  const int panel_x[2] = {kMargin, 2 * kMargin + column_width(c.width, scale, 0)};
  const int row_y[2] = {title_height() + kMargin + label_height(),
                        title_height() + 2 * kMargin + 2 * label_height() + c.height * scale};
  std::vector<Image> animation;
  std::vector<uint32_t> previous;  // each sample's overwrites at the last frame
  uint64_t overwritten_total = 0;
  for (int f = 0; f < c.frames; ++f) {
    const double fraction = double(f + 1) / double(c.frames);
    const int tiles_done = int(std::ceil(fraction * tiles));
    const size_t drawn = size_t(std::ceil(fraction * double(triangles)));
    Stats raster_stats;
    const Frame raster =
        rasterizer->render(first_triangles(scene, drawn), raster_settings, raster_stats);
    // the first m triangles draw as they did in the last frame: what this step adds to a
    // sample's overwrites, it overwrote in this step
    std::vector<uint32_t> overwrites = overwrites_per_sample(raster);
    if (previous.empty()) previous.assign(overwrites.size(), 0);
    auto overwritten = [&](size_t i) { return overwrites[i] > previous[i]; };
    overwritten_total = 0;
    for (const uint32_t o : overwrites) overwritten_total += o;

    Canvas canvas(order_view_width(c.width, scale), order_view_height(c.height, scale),
                  *c.style.theme);
    const Theme& theme = canvas.theme();
    draw_title(canvas,
               "Loop order, frame " + std::to_string(f + 1) + "/" + std::to_string(c.frames) +
                   ": " + c.raycaster + " vs " + c.rasterizer,
               scene_and_size(c.scene, c.width, c.height) + ". Ray casting: tile " +
                   std::to_string(tiles_done) + "/" + std::to_string(tiles) +
                   "; rasterization: triangle " + std::to_string(drawn) + "/" +
                   std::to_string(triangles) + ", overwrites " +
                   short_count(double(overwritten_total)));
    auto tile_done = [&](int x, int y) { return (y / kTile) * tiles_x + x / kTile < tiles_done; };
    auto everywhere = [](int, int) { return true; };
    auto never = [](size_t) { return false; };
    for (int row = 0; row < 2; ++row) {
      const bool depth = row == 1;
      for (int column = 0; column < 2; ++column)
        draw_text(canvas, panel_x[column], row_y[row] - label_height(), kCaptions[column][row],
                  theme.text);
      draw_buffer(canvas, panel_x[0], row_y[row], scale, cast, depth, shades, tile_done, never);
      draw_buffer(canvas, panel_x[1], row_y[row], scale, raster, depth, shades, everywhere,
                  overwritten);
      // the tile being cast
      if (tiles_done < tiles || f + 1 < c.frames) {
        const int t = std::min(tiles_done, tiles) - 1;
        const int tx = (t % tiles_x) * kTile, ty = (t / tiles_x) * kTile;
        for (int k = 0; k < std::max(2, scale / 2); ++k)
          canvas.frame_rect(panel_x[0] + tx * scale + k, row_y[row] + ty * scale + k,
                            std::min(kTile, c.width - tx) * scale - 2 * k,
                            std::min(kTile, c.height - ty) * scale - 2 * k, kYellow);
      }
    }
    draw_legend(canvas, kMargin, row_y[1] + c.height * scale + kMargin,
                legend_width(canvas.width()), order_legend(theme));
    if (c.style.inspect) c.style.inspect(canvas);
    animation.push_back(canvas.to_image());
    previous = std::move(overwrites);
  }

  // Step 3: the animation and its frames, all or none.
  std::vector<int> delays(animation.size(), centiseconds(c.delay));
  delays.back() = centiseconds(c.hold);
  OutputBatch files;
  write_gif(files.add(c.out), animation, delays, kept_colors(*c.style.theme));
  for (int f = 0; f < c.frames; ++f)
    write_image(files.add(order_frame_path(c.out, f)), animation[size_t(f)]);
  files.commit();
  log << "wrote " << c.out << " and " << c.frames << " frames (" << order_frame_path(c.out, 0)
      << " ...): " << tiles << " tiles, " << triangles << " triangles, " << overwritten_total
      << " overwrites (depth tests passed at a sample already written)\n";
  return kExitSuccess;
}

}  // namespace rvr::viz

// SPDX-License-Identifier: Apache-2.0
// rvr viz grid: the cells one ray marches through (raycast/grid.h, Amanatides and Woo's
// 3D-DDA), drawn on the grid seen along the axis the ray moves least on, each cell shaded by
// the triangles its column holds; beside it, raycast:grid's cells-visited heat map with the
// ray's pixel marked.
#include <algorithm>
#include <memory>
#include <ostream>

#include "app/cli/exit_codes.h"
#include "app/cli/renderers.h"
#include "app/viz/chart.h"
#include "app/viz/font.h"
#include "app/viz/views.h"
#include "common/render/registry.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "common/util/output_file.h"
#include "common/view/samples.h"
#include "raycast/grid.h"

namespace rvr::viz {

namespace {
constexpr int kMargin = 12;
constexpr int kSlicePixels = 400;  // the slice panel's longer side
constexpr Rgb kVisited{250, 150, 60};

// Grey for a column's triangles: none is the theme's empty, few dark, many light.
Rgb occupancy_shade(uint64_t n, uint64_t most, const Theme& theme) {
  if (n == 0) return theme.empty;
  const auto v = uint8_t(60 + 120 * n / std::max<uint64_t>(most, 1));
  return {v, v, uint8_t(v + 20)};
}

std::vector<LegendItem> grid_legend(const Theme& theme) {
  return {{occupancy_shade(1, 4, theme), "a column with few triangles"},
          {occupancy_shade(4, 4, theme), "with many"},
          {theme.empty, "with none"},
          {kVisited, "a cell the ray visits"},
          {kRed, "its path, from the entry cell (ringed)", LegendItem::Mark::Line},
          {theme.text, "towards the eye", LegendItem::Mark::Line},
          {kRed, "the ray's pixel", LegendItem::Mark::Outline}};
}
}  // namespace

std::unique_ptr<raycast::UniformGrid> grid_of(const Scene& scene) {
  std::vector<uint32_t> all(scene.mesh.triangle_count());
  for (size_t i = 0; i < all.size(); ++i) all[i] = uint32_t(i);
  return std::make_unique<raycast::UniformGrid>(scene.mesh, all, raycast::kDefaultGridDensity);
}

GridMarch march_through_pixel(const raycast::UniformGrid& grid, const Camera& camera, int x,
                              int y) {
  GridMarch m;
  m.resolution = grid.resolution();
  const Ray ray = camera.ray_through(sample_position(x, y, sample_pattern_sixteenths(1)[0]));
  Hit hit;
  raycast::RayCounters counters;
  grid.closest_hit(ray, hit, counters,
                   [&](int cx, int cy, int cz) { m.cells.emplace_back(cx, cy, cz); });
  m.hit = hit.valid();
  return m;
}

void check_grid_pixel(const GridCommand& c) {
  if (c.pixel_x >= c.width || c.pixel_y >= c.height)
    throw_input_error("--pixel " + std::to_string(c.pixel_x) + "," + std::to_string(c.pixel_y) +
                      " is outside the " + std::to_string(c.width) + "x" +
                      std::to_string(c.height) + " image");
}

int run_grid(const GridCommand& c, std::ostream& log) {
  check_grid_pixel(c);
  check_output_path(c.out);
  check_image_format(c.out);
  const Scene scene = load_scene(c.scene);
  RenderSettings settings;
  settings.width = c.width;
  settings.height = c.height;
  settings.shading = scene.shading;
  const Camera camera = make_camera(scene, settings);

  // Step 1: the cells-visited heat map, raycast:grid's own cost.
  settings.collect_cost = true;
  settings.cost_measure = CostMeasure::GridCells;
  Stats stats;
  const Frame frame = all_renderers().create("raycast:grid")->render(scene, settings, stats);
  ValueGrid visited{frame.width, frame.height,
                    std::vector<uint64_t>(frame.cost.begin(), frame.cost.end())};

  // The ray: the pixel asked for, else the one whose march is longest.
  int px = c.pixel_x, py = c.pixel_y;
  if (px < 0 || py < 0) {
    const size_t longest = size_t(std::max_element(visited.values.begin(), visited.values.end()) -
                                  visited.values.begin());
    px = int(longest % size_t(c.width));
    py = int(longest / size_t(c.width));
  }

  // Step 2: its march, and the grid's occupancy along the axis the ray moves least on.
  const std::unique_ptr<raycast::UniformGrid> built = grid_of(scene);
  const raycast::UniformGrid& grid = *built;
  const GridMarch m = march_through_pixel(grid, camera, px, py);
  const glm::ivec3 r = grid.resolution();
  int drop = 2;  // the axis projected away: the one the march advanced least along
  if (!m.cells.empty()) {
    const glm::ivec3 span = glm::abs(m.cells.back() - m.cells.front());
    drop = span.x <= span.y && span.x <= span.z ? 0 : span.y <= span.z ? 1 : 2;
  }
  const int u = drop == 0 ? 1 : 0, v = drop == 2 ? 1 : 2;
  ValueGrid column{r[u], r[v], std::vector<uint64_t>(size_t(r[u]) * size_t(r[v]))};
  for (int z = 0; z < r.z; ++z)
    for (int y = 0; y < r.y; ++y)
      for (int x = 0; x < r.x; ++x) {
        const glm::ivec3 cell(x, y, z);
        column.values[size_t(r[v] - 1 - cell[v]) * size_t(r[u]) + size_t(cell[u])] +=
            grid.triangles_in_cell(x, y, z);
      }

  // Step 3: the picture: slice left, heat map right, the legend below.
  const int cell = std::max(1, kSlicePixels / std::max(r[u], r[v]));
  const int slice_w = cell * r[u], slice_h = cell * r[v];
  const int beside = 4 * kMargin + std::max(slice_w, kSlicePixels) + kColorBarWidth;
  const int scale = view_scale(c.style.scale, c.width, beside);
  const int top = title_height() + kMargin + label_height();
  const std::string heat_caption = "raycast:grid: cells visited per pixel";
  const int hx = 2 * kMargin + std::max(slice_w, kSlicePixels);
  const int width = std::max(
      hx + std::max(c.width * scale + kMargin + kColorBarWidth, text_width(heat_caption)) + kMargin,
      kSlideWidth * 3 / 4);
  const int panels = std::max(slice_h, color_bar_height(c.height * scale));
  const std::vector<LegendItem> legend = grid_legend(*c.style.theme);
  Canvas canvas(width,
                top + panels + 2 * kMargin + legend_height(width - 2 * kMargin, legend) + kMargin,
                *c.style.theme);
  const Theme& theme = canvas.theme();
  const char axis[3] = {'x', 'y', 'z'};
  draw_title(canvas,
             "Grid marching (3D-DDA): the ray through pixel " + std::to_string(px) + "," +
                 std::to_string(py),
             scene_and_size(c.scene, c.width, c.height) + ", grid " + std::to_string(r.x) + "x" +
                 std::to_string(r.y) + "x" + std::to_string(r.z) + ": this ray visits " +
                 std::to_string(m.cells.size()) + " cells and " + (m.hit ? "hits" : "misses") +
                 "; the frame visits " + short_count(double(visited.sum())) + " cells");
  draw_text(canvas, kMargin, top - label_height(),
            std::string("the grid seen along ") + axis[drop] + " (" + axis[u] + " right, " +
                axis[v] + " up)",
            theme.text);
  const uint64_t most = column.max();
  for (int j = 0; j < r[v]; ++j)
    for (int i = 0; i < r[u]; ++i)
      canvas.fill_rect(kMargin + i * cell, top + j * cell, cell, cell,
                       occupancy_shade(column.at(i, j), most, theme));
  // the visited cells, and the path through their centres
  auto centre = [&](glm::ivec3 cc) {
    return glm::ivec2(kMargin + cc[u] * cell + cell / 2,
                      top + (r[v] - 1 - cc[v]) * cell + cell / 2);
  };
  for (const glm::ivec3 cc : m.cells) {
    const int sx = kMargin + cc[u] * cell, sy = top + (r[v] - 1 - cc[v]) * cell;
    canvas.fill_rect(sx + 1, sy + 1, std::max(cell - 2, 1), std::max(cell - 2, 1), kVisited);
  }
  if (cell >= 4) {
    for (int i = 0; i <= r[u]; ++i)
      canvas.fill_rect(kMargin + i * cell, top, 1, slice_h, theme.rule);
    for (int j = 0; j <= r[v]; ++j)
      canvas.fill_rect(kMargin, top + j * cell, slice_w, 1, theme.rule);
  }
  for (size_t k = 1; k < m.cells.size(); ++k) {
    const glm::ivec2 a = centre(m.cells[k - 1]), b = centre(m.cells[k]);
    for (const glm::ivec2 d : {glm::ivec2(0, 0), glm::ivec2(1, 0), glm::ivec2(0, 1)})
      canvas.line(a + d, b + d, kRed);
  }
  if (!m.cells.empty()) {
    // the entry ringed; towards the eye, the march's direction reversed to the panel's edge
    const glm::ivec2 entry = centre(m.cells.front());
    canvas.frame_rect(entry.x - cell, entry.y - cell, 2 * cell, 2 * cell, kRed);
    const glm::vec2 back = -glm::vec2(centre(m.cells.back()) - entry);
    if (glm::length(back) > 0.0f) {
      const glm::vec2 dir = glm::normalize(back);
      const glm::vec2 lo{float(kMargin), float(top)};
      const glm::vec2 hi{float(kMargin + slice_w - 1), float(top + slice_h - 1)};
      glm::vec2 p(entry);
      while (glm::all(glm::greaterThan(p, lo)) && glm::all(glm::lessThan(p, hi))) p += dir;
      canvas.line(entry, glm::ivec2(p), theme.text);
    }
  }

  draw_text(canvas, hx, top - label_height(), heat_caption, theme.text);
  draw_heatmap(canvas, hx, top, visited, visited.max(), scale);
  canvas.frame_rect(hx + px * scale - 3 - scale, top + py * scale - 3 - scale, 2 * scale + 7,
                    2 * scale + 7, kRed);
  draw_color_bar(canvas, hx + c.width * scale + kMargin, top, c.height * scale, visited.max(),
                 "cells");
  draw_legend(canvas, kMargin, top + panels + 2 * kMargin, width - 2 * kMargin, legend);
  c.style.write(canvas, c.out);
  log << "wrote " << c.out << ": grid " << r.x << "x" << r.y << "x" << r.z << ", the ray through "
      << px << "," << py << " visits " << m.cells.size() << " cells, the frame " << visited.sum()
      << "\n";
  return kExitSuccess;
}

}  // namespace rvr::viz

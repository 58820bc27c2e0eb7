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
#include "app/viz/colormap.h"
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
constexpr int kMargin = 10;
constexpr int kLabel = kCellHeight + 4;
constexpr int kSlicePixels = 360;  // the slice panel's longer side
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

  // Step 3: the picture: slice left, heat map right.
  const int cell = std::max(1, kSlicePixels / std::max(r[u], r[v]));
  const int slice_w = cell * r[u], slice_h = cell * r[v];
  const int top = kTitleHeight + kMargin + kLabel;
  Canvas canvas(std::max(3 * kMargin + slice_w + c.width + kColorBarWidth, 70 * kCellWidth),
                top + std::max(slice_h, c.height) + kMargin + 2 * kCellHeight);
  const char axis[3] = {'x', 'y', 'z'};
  draw_title(canvas,
             "Grid marching (3D-DDA): the ray through pixel " + std::to_string(px) + "," +
                 std::to_string(py),
             "grid " + std::to_string(r.x) + "x" + std::to_string(r.y) + "x" + std::to_string(r.z) +
                 ", " + std::to_string(m.cells.size()) + " cells visited, " +
                 (m.hit ? "hit" : "missed") + "; total " + short_count(double(visited.sum())) +
                 " cells for the frame");
  draw_text(canvas, kMargin, top - kLabel,
            std::string("cells seen along ") + axis[drop] + " (" + axis[u] + " right, " + axis[v] +
                " up): triangles per column",
            kWhite);
  const uint64_t most = column.max();
  for (int j = 0; j < r[v]; ++j)
    for (int i = 0; i < r[u]; ++i) {
      const uint64_t n = column.at(i, j);
      const Rgb shade = n == 0 ? kBlack
                               : Rgb{uint8_t(40 + 100 * n / std::max<uint64_t>(most, 1)),
                                     uint8_t(40 + 100 * n / std::max<uint64_t>(most, 1)),
                                     uint8_t(60 + 100 * n / std::max<uint64_t>(most, 1))};
      canvas.fill_rect(kMargin + i * cell, top + j * cell, cell, cell, shade);
    }
  // the visited cells in order, dark to bright along the march
  for (size_t k = 0; k < m.cells.size(); ++k) {
    const glm::ivec3 cc = m.cells[k];
    const int sx = kMargin + cc[u] * cell, sy = top + (r[v] - 1 - cc[v]) * cell;
    const Rgb col = viridis(m.cells.size() > 1 ? float(k) / float(m.cells.size() - 1) : 1.0f);
    canvas.fill_rect(sx + 1, sy + 1, std::max(cell - 2, 1), std::max(cell - 2, 1), col);
  }
  if (cell >= 4)
    for (int i = 0; i <= r[u]; ++i)
      canvas.fill_rect(kMargin + i * cell, top, 1, slice_h, kDarkGrey);
  if (cell >= 4)
    for (int j = 0; j <= r[v]; ++j)
      canvas.fill_rect(kMargin, top + j * cell, slice_w, 1, kDarkGrey);

  const int hx = 2 * kMargin + slice_w;
  draw_text(canvas, hx, top - kLabel, "raycast:grid: cells visited per pixel", kWhite);
  draw_heatmap(canvas, hx, top, visited, visited.max());
  canvas.frame_rect(hx + px - 3, top + py - 3, 7, 7, kRed);
  draw_color_bar(canvas, hx + c.width + kMargin, top, std::max(c.height, 40), visited.max(),
                 "cells");
  draw_text(canvas, kMargin, top + std::max(slice_h, c.height) + kMargin / 2,
            "march order: dark (entry) to yellow (last cell); red square: the ray's pixel", kGrey);
  canvas.write(c.out);
  log << "wrote " << c.out << ": grid " << r.x << "x" << r.y << "x" << r.z << ", the ray through "
      << px << "," << py << " visits " << m.cells.size() << " cells, the frame " << visited.sum()
      << "\n";
  return kExitSuccess;
}

}  // namespace rvr::viz

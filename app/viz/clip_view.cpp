// SPDX-License-Identifier: Apache-2.0
// rvr viz clip: near-plane clipping (raster/clip.h) seen from above. Two diagrams of the
// scene in view space (right along x, depth up, the eye at the bottom): before, every
// triangle whole, those that cross the near plane outlined in yellow and those wholly in
// front of it in red; after, what the clipper keeps, each clipped triangle's pieces (the fan
// of its clipped polygon) in their own colours. Beside them, raster:tiled's image with that
// near plane: the mesh cut open.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <ostream>

#include "app/cli/exit_codes.h"
#include "app/cli/renderers.h"
#include "app/viz/chart.h"
#include "app/viz/font.h"
#include "app/viz/views.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "common/util/output_file.h"
#include "raster/clip.h"
#include "raster/setup.h"

namespace rvr::viz {

namespace {

constexpr int kMargin = 12;
constexpr int kDiagram = 360;  // each diagram's side
constexpr std::array<Rgb, 4> kPieceColors = {
    {{90, 160, 250}, {250, 150, 60}, {90, 220, 140}, {220, 110, 220}}};

// The clip-space vertices of triangle i.
void clip_vertices(const Scene& scene, const Camera& camera, size_t i, glm::vec4 out[3]) {
  const Triangle t = scene.mesh.triangle(i);
  for (int k = 0; k < 3; ++k) out[k] = camera.clip_from_world() * glm::vec4(t.p[k], 1.0f);
}

raster::ClipPlanes near_only(const Camera& camera) {
  raster::ClipPlanes planes = raster::make_front_end(camera, false).planes;
  // only near matters here: the far plane and the guard band out of the way
  planes.far = std::numeric_limits<float>::max();
  planes.guard_x = planes.guard_y = std::numeric_limits<float>::max();
  return planes;
}

// Maps clip space (x, w) to a diagram: x across, w (view depth) up.
struct Diagram {
  int x0, y0;
  float x_lo, x_hi, w_lo, w_hi;
  glm::ivec2 operator()(glm::vec4 c) const {
    const float fx = (c.x - x_lo) / (x_hi - x_lo), fy = (c.w - w_lo) / (w_hi - w_lo);
    return {x0 + int(fx * (kDiagram - 1)), y0 + kDiagram - 1 - int(fy * (kDiagram - 1))};
  }
};

void outline(Canvas& canvas, const Diagram& d, const glm::vec4* v, int n, Rgb c) {
  for (int k = 0; k < n; ++k) canvas.line(d(v[k]), d(v[(k + 1) % n]), c);
}

// The eye at the bottom, and the view's two side planes x = -w and x = w as far as the
// diagram reaches.
void draw_eye_and_frustum(Canvas& canvas, const Diagram& d, Rgb c) {
  const glm::vec4 eye(0.0f);
  for (const float side : {-1.0f, 1.0f}) {
    const float reach = std::min(d.w_hi, side > 0.0f ? d.x_hi : -d.x_lo);
    if (reach > 0.0f) canvas.line(d(eye), d(glm::vec4(side * reach, 0.0f, 0.0f, reach)), c);
  }
  const glm::ivec2 e = d(eye);
  canvas.fill_rect(e.x - 4, e.y - 8, 9, 9, c);
  draw_text(canvas, e.x + 8, e.y - line_height(kSmallText), "eye", c, kSmallText);
}

std::vector<LegendItem> clip_legend(const Theme& theme) {
  return {
      {theme.muted, "kept whole", LegendItem::Mark::Line},
      {kYellow, "crosses the near plane: cut", LegendItem::Mark::Line},
      {kRed, "between the eye and the near plane: discarded", LegendItem::Mark::Line},
      {theme.rule, "beyond a side of the view: rejected", LegendItem::Mark::Line},
      {kPieceColors[0], "after: a cut triangle's pieces, one colour each", LegendItem::Mark::Line},
      {kCyan, "the near plane", LegendItem::Mark::Line},
      {theme.text, "the eye and the view's sides", LegendItem::Mark::Line}};
}

}  // namespace

ClipCounts count_near_clipping(const Scene& scene, const Camera& camera) {
  const raster::ClipPlanes planes = near_only(camera);
  ClipCounts counts;
  for (size_t i = 0; i < scene.mesh.triangle_count(); ++i) {
    glm::vec4 clip[3];
    clip_vertices(scene, camera, i, clip);
    raster::ClipVertex polygon[raster::kMaxClipVertices];
    int n = 0;
    ++counts.triangles;
    switch (raster::clip_triangle(planes, clip, polygon, n)) {
      case raster::ClipResult::Inside: break;
      case raster::ClipResult::Culled:
        if (clip[0].w < planes.near && clip[1].w < planes.near && clip[2].w < planes.near)
          ++counts.in_front;
        else
          ++counts.outside_view;
        break;
      case raster::ClipResult::Clipped:
        ++counts.crossing;
        counts.pieces += uint64_t(std::max(n - 2, 0));
        break;
    }
  }
  return counts;
}

int run_clip(const ClipCommand& c, std::ostream& log) {
  if (c.near && !(std::isfinite(*c.near) && *c.near > 0.0f))
    throw_input_error("--near must be a finite distance > 0, got " + std::to_string(*c.near));
  check_output_path(c.out);
  check_image_format(c.out);
  Scene scene = load_scene(c.scene);
  RenderSettings settings;
  settings.width = c.width;
  settings.height = c.height;
  settings.shading = scene.shading;
  // Step 1: the near plane, by default through the middle of the scene's depth.
  if (c.near) {
    scene.camera.near = *c.near;
  } else {
    const Camera camera = make_camera(scene, settings);
    float lo = std::numeric_limits<float>::infinity(), hi = 0.0f;
    for (const glm::vec3& p : scene.mesh.positions) {
      const float depth = glm::dot(p - camera.eye(), camera.forward());
      lo = std::min(lo, depth);
      hi = std::max(hi, depth);
    }
    if (!(hi > 0.0f)) throw_input_error(c.scene + ": nothing lies in front of the camera");
    scene.camera.near = std::max(0.5f * (std::max(lo, 0.0f) + hi), scene.camera.near);
  }
  if (!(scene.camera.near < scene.camera.far))
    throw_input_error("--near " + std::to_string(scene.camera.near) +
                      " is not before the far plane " + std::to_string(scene.camera.far));
  const Camera camera = make_camera(scene, settings);
  const raster::ClipPlanes planes = near_only(camera);
  const ClipCounts counts = count_near_clipping(scene, camera);

  // Step 2: the diagrams' extent: the triangles in front of the eye, and the near plane.
  const int scale = view_scale(c.style.scale, c.width, 4 * kMargin + 2 * kDiagram);
  const int top = title_height() + kMargin + label_height();
  Diagram before{
      kMargin, top, std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
      0.0f,    0.0f};
  for (size_t i = 0; i < scene.mesh.triangle_count(); ++i) {
    glm::vec4 clip[3];
    clip_vertices(scene, camera, i, clip);
    for (const glm::vec4& v : clip)
      if (v.w > 0.0f) {
        before.x_lo = std::min(before.x_lo, v.x);
        before.x_hi = std::max(before.x_hi, v.x);
        before.w_hi = std::max(before.w_hi, v.w);
      }
  }
  if (!(before.x_lo < before.x_hi)) before.x_lo = -1.0f, before.x_hi = 1.0f;
  before.w_hi = std::max(before.w_hi, planes.near * 1.5f);
  Diagram after = before;
  after.x0 = 2 * kMargin + kDiagram;

  const int width = 4 * kMargin + 2 * kDiagram + c.width * scale;
  const int panels = std::max(kDiagram, c.height * scale);
  const std::vector<LegendItem> legend = clip_legend(*c.style.theme);
  Canvas canvas(width,
                top + panels + 2 * kMargin + label_height() +
                    legend_height(width - 2 * kMargin, legend) + kMargin,
                *c.style.theme);
  const Theme& theme = canvas.theme();
  draw_title(canvas,
             "Near-plane clipping at depth " + short_count(planes.near) + ": " +
                 scene_and_size(c.scene, c.width, c.height),
             std::to_string(counts.triangles) + " triangles: " + std::to_string(counts.crossing) +
                 " cross the plane (cut into " + std::to_string(counts.pieces) + " pieces), " +
                 std::to_string(counts.in_front) +
                 " lie wholly between the eye and the plane (discarded), " +
                 std::to_string(counts.outside_view) + " outside the view");
  draw_text(canvas, before.x0, top - label_height(), "before, seen from above", theme.text);
  draw_text(canvas, after.x0, top - label_height(), "after: what the clipper keeps", theme.text);
  draw_text(canvas, 3 * kMargin + 2 * kDiagram, top - label_height(),
            "raster:tiled with this near plane", theme.text);
  for (const Diagram& d : {before, after})
    canvas.fill_rect(d.x0, d.y0, kDiagram, kDiagram, theme.empty);
  draw_legend(canvas, kMargin, top + panels + 2 * kMargin + label_height(), width - 2 * kMargin,
              legend);

  // Step 3: every triangle, before and after.
  for (size_t i = 0; i < scene.mesh.triangle_count(); ++i) {
    glm::vec4 clip[3];
    clip_vertices(scene, camera, i, clip);
    raster::ClipVertex polygon[raster::kMaxClipVertices];
    int n = 0;
    const raster::ClipResult result = raster::clip_triangle(planes, clip, polygon, n);
    const bool behind_eye = clip[0].w <= 0.0f && clip[1].w <= 0.0f && clip[2].w <= 0.0f;
    if (behind_eye) continue;
    if (result == raster::ClipResult::Inside) {
      outline(canvas, before, clip, 3, theme.muted);
      outline(canvas, after, clip, 3, theme.muted);
      continue;
    }
    if (result == raster::ClipResult::Culled) {  // in front of near (red) or off to a side
      const bool in_front =
          clip[0].w < planes.near && clip[1].w < planes.near && clip[2].w < planes.near;
      outline(canvas, before, clip, 3, in_front ? kRed : theme.rule);
      continue;
    }
    // clipped: the fan of its polygon, as the rasterizer sets it up
    for (int k = 1; k + 1 < n; ++k) {
      const glm::vec4 piece[3] = {polygon[0].clip, polygon[k].clip, polygon[k + 1].clip};
      outline(canvas, after, piece, 3, kPieceColors[size_t(k - 1) % kPieceColors.size()]);
    }
  }
  // the crossing triangles again, last, so that they stand out
  for (size_t i = 0; i < scene.mesh.triangle_count(); ++i) {
    glm::vec4 clip[3];
    clip_vertices(scene, camera, i, clip);
    raster::ClipVertex polygon[raster::kMaxClipVertices];
    int n = 0;
    if (raster::clip_triangle(planes, clip, polygon, n) == raster::ClipResult::Clipped)
      outline(canvas, before, clip, 3, kYellow);
  }
  for (const Diagram& d : {before, after}) {
    const int y = d(glm::vec4(0.0f, 0.0f, 0.0f, planes.near)).y;
    canvas.fill_rect(d.x0, y, kDiagram, 2, kCyan);
    draw_text(canvas, d.x0 + 4, y + 4, "near", kCyan, kSmallText);
    draw_eye_and_frustum(canvas, d, theme.text);
  }

  // Step 4: the rasterizer's image with that near plane.
  Stats stats;
  const Frame frame = all_renderers().create("raster:tiled")->render(scene, settings, stats);
  const int ix = 3 * kMargin + 2 * kDiagram;
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x)
      canvas.fill_rect(ix + x * scale, top + y * scale, scale, scale,
                       to_display(frame.color[frame.index(x, y)]));
  draw_text(canvas, kMargin, top + panels + kMargin,
            "raster:tiled counted: " + std::to_string(stats.count(counter::kTrianglesClipped)) +
                " clipped, " + std::to_string(stats.count(counter::kTrianglesAfterClipping)) +
                " after clipping (all planes)",
            theme.muted);
  c.style.write(canvas, c.out);
  log << "wrote " << c.out << ": near " << planes.near << ", " << counts.crossing
      << " triangles cross it (" << counts.pieces << " pieces), " << counts.in_front
      << " in front of it\n";
  return kExitSuccess;
}

}  // namespace rvr::viz

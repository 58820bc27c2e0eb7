// raster:tiled against gl:llvmpipe, a production pipeline: both snap vertices to 1/256 pixel
// and give samples on an edge by the top-left rule, so on views where the near plane cuts
// nothing their ids agree on at least 99.99% of the covered samples (over all views), every
// disagreement lies within 1/128 pixel of an edge (GL's viewport arithmetic rounds a vertex
// to the other side of a snap boundary) or where two surfaces cross, and where the ids agree
// the colours agree within 2/255 (8-bit sRGB) except where raster:tiled's barycentrics, taken
// on the snapped triangle, are themselves off (counted and printed). Every built-in scene,
// the bunny and the Cornell box, fixed views around each, spp 1 and 4; each case prints its
// figures and the worst view of each figure is printed at the end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "common/compare.h"
#include "common/image_io.h"
#include "common/samples.h"
#include "common/scene_loader.h"
#include "common/shading.h"
#include "gl/gl_renderer.h"
#include "raster/renderers.h"
#include "tests/gl/exact_hit.h"

namespace rvr {
namespace {

constexpr int kWidth = 160, kHeight = 120;

struct View {
  const char* name;
  glm::vec3 from;  // direction from the scene's centre to the eye
  float distance;  // in scene radii
};

// Outside the scene at 3 radii (a 45 degree fov sees all of it), from above, at a grazing
// angle to the xz and xy planes, and close up at 1.8 radii; near plane at 1% of a radius.
const View kViews[] = {{"front", {0.0f, 0.0f, 1.0f}, 3.0f},
                       {"above-left", {-1.0f, 1.2f, 1.0f}, 3.0f},
                       {"grazing", {1.0f, 0.06f, 0.2f}, 3.0f},
                       {"close", {0.3f, -0.4f, 1.0f}, 1.8f}};

CameraParams orbit(const Scene& scene, const View& view) {
  const Bounds b = scene.bounds();
  const float radius = 0.5f * glm::length(b.extent());
  CameraParams c = scene.camera;
  c.target = b.center();
  c.eye = b.center() + view.distance * radius * glm::normalize(view.from);
  c.up = {0.0f, 1.0f, 0.0f};
  c.fov_y_degrees = 45.0f;
  c.near = 0.01f * radius;
  c.far = 10.0f * radius;
  return c;
}

// Whether every vertex lies between the near and far planes: nothing is clipped.
bool planes_cut_nothing(const Scene& scene, const Camera& camera) {
  for (const glm::vec3& p : scene.mesh.positions) {
    const float d = camera.depth_of(p);
    if (!(d > camera.params().near && d < camera.params().far)) return false;
  }
  return true;
}

struct Figures {
  uint64_t covered = 0, mismatches = 0, off_edge = 0, depth_ties = 0;
  int colour = 0;  // largest 8-bit sRGB channel difference on id-equal samples
  // Id-equal samples more than 2/255 apart because raster:tiled is: it interpolates on the
  // snapped triangle (raster/fragment.h), so a sliver's barycentrics move with its snapped
  // vertices, while GL interpolates on the exact one (gl within 2/255 of shade() of the exact
  // hit there, raster:tiled not).
  uint64_t raster_snapped_colour = 0;
  int colour_besides_those = 0;  // the largest difference on the other id-equal samples
  double id_mismatch() const { return covered ? double(mismatches) / double(covered) : 0.0; }
};

int largest_difference(glm::vec3 a, glm::vec3 b) {
  int d = 0;
  for (int k = 0; k < 3; ++k)
    d = std::max(d, std::abs(int(linear_to_srgb8(a[k])) - int(linear_to_srgb8(b[k]))));
  return d;
}

Figures compare(const Scene& scene, const Camera& camera, const Frame& tiled, const Frame& gl,
                ShadingMode mode) {
  const FrameComparison c = compare_frames(tiled, gl, scene, camera, 1.0 / 128.0);
  Figures f;
  f.covered = c.covered;
  f.mismatches = c.id_mismatches;
  f.off_edge = c.id_mismatches_off_edge;
  f.depth_ties = c.depth_ties;
  const ShadingContext context = make_shading_context(scene, camera, mode);
  const auto pattern = sample_pattern_sixteenths(tiled.spp);
  for (size_t i = 0; i < tiled.sample_count(); ++i) {
    if (tiled.triangle[i] != gl.triangle[i]) continue;
    const int d = largest_difference(tiled.color[i], gl.color[i]);
    f.colour = std::max(f.colour, d);
    if (d <= 2) {
      f.colour_besides_those = std::max(f.colour_besides_those, d);
      continue;
    }
    // Which of the two is off: shade() of the exact hit at this sample decides.
    const size_t pixel = i / size_t(tiled.spp);
    const glm::vec2 at =
        sample_position(int(pixel % size_t(tiled.width)), int(pixel / size_t(tiled.width)),
                        pattern[i % size_t(tiled.spp)]);
    const Triangle t = scene.mesh.triangle(tiled.triangle[i]);
    const auto hit = testing::exact_hit(camera, t, tiled.triangle[i], glm::dvec2(at));
    const glm::vec3 exact = hit ? shade(context, t, *hit) : glm::vec3(-1.0f);
    if (largest_difference(gl.color[i], exact) <= 2 &&
        largest_difference(tiled.color[i], exact) > 2)
      ++f.raster_snapped_colour;
    else
      f.colour_besides_those = std::max(f.colour_besides_those, d);
  }
  EXPECT_GT(c.covered, 0u) << "the view shows nothing";
  // Every disagreement within 1/128 pixel of an edge, or where two surfaces cross (gen:soup's
  // triangles intersect: at the crossing the depth order is a tie of rounding).
  EXPECT_EQ(c.unexplained, 0u) << "samples off every edge and off every depth tie differ: "
                               << c.first_unexplained;
  EXPECT_LE(f.colour_besides_those, 2)
      << "colours of id-equal samples differ by more than 2/255, and not by raster:tiled's "
         "snapped barycentrics";
  return f;
}

struct Worst {
  double value = -1.0;
  std::string where;
  void offer(double v, const std::string& w) {
    if (v > value) value = v, where = w;
  }
};

TEST(GlEquivalence, RasterTiledAndLlvmpipeAgreeOnEveryScene) {
  std::vector<std::string> sources = {"gen:sphere?tris=20000", "gen:soup?tris=1000&seed=1",
                                      "gen:terrain?tris=20000&seed=1", "gen:stack?layers=4",
                                      "gen:plane?tris=20000"};
  for (const char* mesh :
       {"/usr/share/glmark2/models/bunny.obj", RVR_SOURCE_DIR "/scenes/cornell_box.json"}) {
    EXPECT_TRUE(std::ifstream(mesh).good()) << mesh << " missing: run scripts/setup.sh";
    sources.push_back(mesh);
  }
  const auto tiled = raster::make_tiled_renderer();
  const auto gl = gl::make_gl_renderer();
  Worst ids, colour, colour_besides;
  Figures total;
  int cases = 0;
  for (const std::string& source : sources) {
    if (!source.starts_with("gen:") && !std::ifstream(source).good()) continue;
    Scene scene = load_scene(source);
    for (const View& view : kViews) {
      scene.camera = orbit(scene, view);
      RenderSettings settings;
      settings.width = kWidth;
      settings.height = kHeight;
      settings.shading = ShadingMode::Phong;
      settings.threads = 2;
      const Camera camera = make_camera(scene, settings);
      ASSERT_TRUE(planes_cut_nothing(scene, camera)) << source << " " << view.name;
      for (int spp : {1, 4}) {
        const std::string where = source + ", " + view.name + ", spp " + std::to_string(spp);
        SCOPED_TRACE(where);
        settings.spp = spp;
        Stats tiled_stats, gl_stats;
        const Frame a = tiled->render(scene, settings, tiled_stats);
        const Frame b = gl->render(scene, settings, gl_stats);
        const Figures f = compare(scene, camera, a, b, settings.shading);
        std::printf(
            "[ figures  ] %-44s %-10s spp %d: ids differ on %llu of %llu covered "
            "(%.4f%%), off-edge %llu (depth ties %llu), colour %d/255 (%d/255 "
            "besides %llu raster-snapped samples)\n",
            source.c_str(), view.name, spp, (unsigned long long)f.mismatches,
            (unsigned long long)f.covered, 100.0 * f.id_mismatch(), (unsigned long long)f.off_edge,
            (unsigned long long)f.depth_ties, f.colour, f.colour_besides_those,
            (unsigned long long)f.raster_snapped_colour);
        ids.offer(f.id_mismatch(), where);
        colour_besides.offer(f.colour_besides_those, where);
        total.covered += f.covered;
        total.mismatches += f.mismatches;
        total.off_edge += f.off_edge;
        total.depth_ties += f.depth_ties;
        total.raster_snapped_colour += f.raster_snapped_colour;
        colour.offer(f.colour, where);
        ++cases;
      }
    }
  }
  std::printf("[ figures  ] %d cases: ids differ on %llu of %llu covered samples (%.5f%%)\n", cases,
              (unsigned long long)total.mismatches, (unsigned long long)total.covered,
              100.0 * total.id_mismatch());
  std::printf("[ figures  ] %d cases; worst id mismatch %.4f%% of covered samples (%s)\n", cases,
              100.0 * ids.value, ids.where.c_str());
  std::printf(
      "[ figures  ] worst colour difference on id-equal samples %d/255 (%s); %llu "
      "samples from raster:tiled's snapped barycentrics; besides those %d/255 (%s)\n",
      int(colour.value), colour.where.c_str(), (unsigned long long)total.raster_snapped_colour,
      int(colour_besides.value), colour_besides.where.c_str());
  std::printf("[ figures  ] off-edge mismatches %llu, all depth ties: %llu\n",
              (unsigned long long)total.off_edge, (unsigned long long)total.depth_ties);
  // The figure, over every view where the planes cut nothing: at 160x120 one tie is
  // 0.01% to 0.1% of a view's covered samples, so per view it would demand none at all.
  EXPECT_LE(total.id_mismatch(), 1e-4) << "ids differ on more than 0.01% of covered samples";
  RecordProperty("worst_id_mismatch_percent", std::to_string(100.0 * ids.value));
  RecordProperty("worst_colour_difference", std::to_string(int(colour.value)));
}

}  // namespace
}  // namespace rvr

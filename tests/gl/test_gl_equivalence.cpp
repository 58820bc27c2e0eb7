// raster:tiled against gl:llvmpipe, a production pipeline: both snap vertices to 1/256 pixel
// and give samples on an edge by the top-left rule, so on views where the near plane cuts
// nothing their ids agree on at least 99.99% of the covered samples, every disagreement lies
// within 1/128 pixel of an edge (a vertex rounded to the other side of a sample), and where
// the ids agree the colours agree within 2/255 (8-bit sRGB). Every built-in scene, the bunny
// and the Cornell box, fixed views around each, spp 1 and 4; each case prints its figures and
// the worst view of each figure is printed at the end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "common/compare.h"
#include "common/image_io.h"
#include "common/scene_loader.h"
#include "gl/gl_renderer.h"
#include "raster/renderers.h"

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
  double id_mismatch = 0.0;  // of covered samples
  uint64_t off_edge = 0;
  int colour = 0;  // largest 8-bit sRGB channel difference on id-equal samples
};

Figures compare(const Scene& scene, const Camera& camera, const Frame& tiled, const Frame& gl) {
  const FrameComparison c = compare_frames(tiled, gl, scene, camera, 1.0 / 128.0);
  Figures f;
  f.id_mismatch = c.covered ? double(c.id_mismatches) / double(c.covered) : 0.0;
  f.off_edge = c.id_mismatches_off_edge;
  for (size_t i = 0; i < tiled.sample_count(); ++i) {
    if (tiled.triangle[i] != gl.triangle[i]) continue;
    for (int k = 0; k < 3; ++k)
      f.colour = std::max(f.colour, std::abs(int(linear_to_srgb8(tiled.color[i][k])) -
                                             int(linear_to_srgb8(gl.color[i][k]))));
  }
  EXPECT_GT(c.covered, 0u) << "the view shows nothing";
  EXPECT_EQ(c.id_mismatches_off_edge, 0u)
      << "samples farther than 1/128 pixel from any edge see different triangles: "
      << c.first_unexplained;
  EXPECT_LE(f.id_mismatch, 1e-4) << "ids differ on more than 0.01% of covered samples";
  EXPECT_LE(f.colour, 2) << "colours of id-equal samples differ by more than 2/255";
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
  Worst ids, colour;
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
        const std::string where =
            source + ", " + view.name + ", spp " + std::to_string(spp);
        SCOPED_TRACE(where);
        settings.spp = spp;
        Stats tiled_stats, gl_stats;
        const Frame a = tiled->render(scene, settings, tiled_stats);
        const Frame b = gl->render(scene, settings, gl_stats);
        const Figures f = compare(scene, camera, a, b);
        std::printf("[ figures  ] %-44s %-10s spp %d: ids differ %.4f%%, off-edge %llu, "
                    "colour %d/255\n",
                    source.c_str(), view.name, spp, 100.0 * f.id_mismatch,
                    (unsigned long long)f.off_edge, f.colour);
        ids.offer(f.id_mismatch, where);
        colour.offer(f.colour, where);
        ++cases;
      }
    }
  }
  std::printf("[ figures  ] %d cases; worst id mismatch %.4f%% of covered samples (%s)\n", cases,
              100.0 * ids.value, ids.where.c_str());
  std::printf("[ figures  ] worst colour difference on id-equal samples %d/255 (%s)\n",
              int(colour.value), colour.where.c_str());
  RecordProperty("worst_id_mismatch_percent", std::to_string(100.0 * ids.value));
  RecordProperty("worst_colour_difference", std::to_string(int(colour.value)));
}

}  // namespace
}  // namespace rvr

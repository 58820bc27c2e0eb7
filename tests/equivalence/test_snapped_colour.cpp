// snapped_colour's one excuse, and the gl row of the suite's table where the build has gl/.
#include <gtest/gtest.h>

#include <algorithm>

#include "common/scene_loader.h"
#include "raster/renderers.h"
#include "tests/equivalence/equivalence_cases.h"
#include "tests/equivalence/snapped_colour.h"

namespace rvr::equivalence {
namespace {

struct Rendered {
  Scene scene;
  RenderSettings settings;
  Frame frame;
};

Rendered rendered() {
  Rendered r{load_scene("gen:sphere?tris=200"), {}, {}};
  r.settings.width = 64;
  r.settings.height = 48;
  r.settings.shading = ShadingMode::Gouraud;
  Stats stats;
  r.frame = raster::make_tiled_renderer()->render(r.scene, r.settings, stats);
  return r;
}

// The frame with one covered sample brightened by 0.2 (the sphere's triangles are large: its
// colour was within 2/255 of the exact hit's before).
Frame brightened(Frame frame) {
  for (size_t i = frame.sample_count() / 2; i < frame.sample_count(); ++i)
    if (frame.triangle[i] != kNoTriangle) {
      frame.color[i] = glm::min(frame.color[i] + 0.2f, glm::vec3(1.0f));
      return frame;
    }
  ADD_FAILURE() << "nothing covered";
  return frame;
}

TEST(SnappedColour, BlamesTheOtherWhenItIsOffTheExactHit) {
  const Rendered r = rendered();
  const Camera camera = make_camera(r.scene, r.settings);
  const Frame other = brightened(r.frame);
  const SnappedColour s = snapped_colour(r.frame, other, r.scene, camera, ShadingMode::Gouraud);
  EXPECT_GT(s.largest_besides, 2) << "the other renderer's error was excused";
  EXPECT_EQ(s.reference_snapped, 0u);
}

TEST(SnappedColour, ExcusesTheReferenceWhenItAloneIsOffTheExactHit) {
  const Rendered r = rendered();
  const Camera camera = make_camera(r.scene, r.settings);
  const Frame reference = brightened(r.frame);
  const SnappedColour s = snapped_colour(reference, r.frame, r.scene, camera, ShadingMode::Gouraud);
  EXPECT_EQ(s.reference_snapped, 1u);
  EXPECT_LE(s.largest_besides, 2);
  EXPECT_GT(s.largest, 2);
}

TEST(EquivalencePairs, HaveTheGlRowExactlyWhereGlIsBuilt) {
  const std::vector<PairContract> pairs = renderer_pairs();
  const auto gl = std::find_if(pairs.begin(), pairs.end(),
                               [](const PairContract& p) { return p.other == "gl:llvmpipe"; });
#ifdef RVR_WITH_GL
  ASSERT_NE(gl, pairs.end());
  EXPECT_TRUE(gl->uncut_views_only && gl->pooled_mismatch_percent && gl->excuse_reference_snapping);
  EXPECT_EQ(gl->thresholds.max_mismatch_percent, 0.01) << "99.99% of covered samples";
  EXPECT_EQ(gl->thresholds.max_unexplained, 0u);
#else
  EXPECT_EQ(gl, pairs.end());
#endif
}

}  // namespace
}  // namespace rvr::equivalence

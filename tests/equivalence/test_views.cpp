// SPDX-License-Identifier: Apache-2.0
// The equivalence suite: every pair of renderer_pairs() on every view of every scene
// (tests/equivalence/equivalence_cases.h), judged per view by the verdict `rvr compare`
// gives (common/compare/verdict.h), with the pair's count floor and its edge-ties-only and
// pipeline-ties-only rules. Each scene is its own test; each prints, per pair, its worst
// view by the share of covered samples that see another triangle, and the largest colour
// and depth differences where the ids agree; a pair judged on pipeline ties prints how many
// of each kind it met.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "app/cli/renderers.h"
#include "common/compare/compare.h"
#include "common/scene/scene_loader.h"
#include "common/shading/shading.h"
#include "common/view/samples.h"
#include "tests/equivalence/equivalence_cases.h"
#include "tests/equivalence/pipeline_ties.h"

namespace rvr::equivalence {
namespace {

// The size of the tests below that draw one scene of their own (each scene of the suite has
// its own: scene_cases).
constexpr int kWidth = 128, kHeight = 96;
constexpr int kRandomViews = 20;

// The worst of one pair over the views of one scene.
struct Worst {
  double mismatch_percent = -1.0;
  std::string mismatch_view;
  double colour = 0.0, depth = 0.0;  // colour in [0, 1] of 8-bit steps; depth relative
  std::string colour_view, depth_view;
  int views = 0;
  std::map<PipelineTie, uint64_t> ties;  // pipeline_ties_only: the mismatches by kind
};

std::string describe(const View& v) {
  const CameraParams& p = v.camera;
  char text[512];
  std::snprintf(text, sizeof text,
                "%s (spp %d, %s; eye (%.9g, %.9g, %.9g) target (%.9g, %.9g, %.9g) up (%.9g, %.9g, "
                "%.9g) fov %.9g near %.9g far %.9g)",
                v.name.c_str(), v.spp, std::string(to_string(v.mode)).c_str(), p.eye.x, p.eye.y,
                p.eye.z, p.target.x, p.target.y, p.target.z, p.up.x, p.up.y, p.up.z,
                p.fov_y_degrees, p.near, p.far);
  return text;
}

// The random views' seed: FNV-1a of the scene's file name, not of its path, so that every
// checkout (and CI's clone) draws the same views.
uint64_t seed_of(const std::string& source) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : std::filesystem::path(source).filename().string())
    h = (h ^ c) * 1099511628211ull;
  return h;
}

// Counts the mismatches of `a` against `b` by pipeline_tie into `ties`, and fails on each
// that it cannot name.
void expect_pipeline_ties(const Frame& a, const Frame& b, const Scene& scene, const Camera& camera,
                          const std::string& where, std::map<PipelineTie, uint64_t>& ties) {
  const auto pattern = sample_pattern_sixteenths(a.spp);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int s = 0; s < a.spp; ++s) {
        const size_t i = a.index(x, y, s);
        if (a.triangle[i] == b.triangle[i]) continue;
        const glm::dvec2 sample(sample_position(x, y, pattern[size_t(s)]));
        const PipelineTie tie = pipeline_tie(camera, scene, sample, a.triangle[i], b.triangle[i]);
        ++ties[tie];
        EXPECT_NE(tie, PipelineTie::None)
            << where << ": pixel (" << x << ", " << y << ") sample " << s << ", triangle "
            << a.triangle[i] << " vs " << b.triangle[i]
            << ": no viewport clip, rounding boundary or depth tie allows it";
        EXPECT_FALSE(tie == PipelineTie::RoundingBoundary && gl_rounds_vertices_alike())
            << where << ": pixel (" << x << ", " << y << ") sample " << s << ", triangle "
            << a.triangle[i] << " vs " << b.triangle[i]
            << ": a rounding boundary, where both pipelines compute each vertex's window "
               "position alike (pipeline_ties.h)";
      }
}

class Equivalence : public ::testing::TestWithParam<SceneCase> {};

TEST_P(Equivalence, EveryPairKeepsItsContractOnEveryView) {
  const std::string source = GetParam().source;
  const int width = GetParam().width, height = GetParam().height;
  Scene scene = load_scene(source);
  const RendererRegistry registry = all_renderers();
  const std::vector<PairContract> pairs = renderer_pairs();
  const std::vector<View> views = views_of(scene, width, height, kRandomViews, seed_of(source));
  std::vector<Worst> worst(pairs.size());

  for (const View& view : views) {
    scene.camera = view.camera;
    RenderSettings settings;
    settings.width = width;
    settings.height = height;
    settings.spp = view.spp;
    settings.shading = view.mode;
    const Camera camera = make_camera(scene, settings);
    std::map<std::string, Frame> frames;  // each renderer once per view
    auto frame_of = [&](const std::string& name) -> const Frame& {
      auto it = frames.find(name);
      if (it == frames.end()) {
        Stats stats;
        it = frames.emplace(name, registry.create(name)->render(scene, settings, stats)).first;
      }
      return it->second;
    };
    for (size_t k = 0; k < pairs.size(); ++k) {
      const PairContract& pair = pairs[k];
      if (pair.uncut_views_only && view.near_plane_cuts) continue;
      const FrameComparison c =
          compare_frames(frame_of(pair.reference), frame_of(pair.other), scene, camera);
      const std::string where =
          pair.reference + " vs " + pair.other + " on " + source + ", " + describe(view);
      Thresholds thresholds = pair.thresholds;
      const std::string scene_file = std::filesystem::path(source).filename().string();
      const auto exception = std::find_if(
          pair.exceptions.begin(), pair.exceptions.end(),
          [&](const ViewException& e) { return e.scene == scene_file && e.view == view.name; });
      const bool excepted = exception != pair.exceptions.end();
      if (excepted) {
        EXPECT_GT(c.id_mismatches, pair.mismatch_count_floor) << where << ": a stale exception";
        EXPECT_GT(100.0 * double(c.id_mismatches),
                  thresholds.max_mismatch_percent.value_or(100.0) * double(c.covered))
            << where << ": a stale exception, the view keeps the contract's percent";
        thresholds.max_mismatch_percent = exception->max_mismatch_percent;
        std::printf(
            "[ excepted ] %s: %llu of %llu covered samples, %.4f%% (limit %.4g%%)\n", where.c_str(),
            (unsigned long long)c.id_mismatches, (unsigned long long)c.covered,
            100.0 * double(c.id_mismatches) / double(c.covered), exception->max_mismatch_percent);
      }
      const double limit = thresholds.max_mismatch_percent.value_or(100.0);
      // with a count floor, or no mismatch allowed at all, every view is judged, and one
      // within the floor passes
      const bool percent_judged =
          pair.mismatch_count_floor > 0 || thresholds.max_mismatch_percent == 0.0 ||
          double(c.covered) >= kMinCoveredShareForPercent * double(c.samples);
      if (!percent_judged || c.id_mismatches <= pair.mismatch_count_floor)
        thresholds.max_mismatch_percent = 100.0;
      const Verdict verdict = judge(c, thresholds);
      EXPECT_NE(verdict.level, VerdictLevel::Fail)
          << where << ": " << verdict.line() << " (limit here " << limit << "%, count floor "
          << pair.mismatch_count_floor << ")\n(contract: " << pair.why << ")"
          << (excepted ? "\n(exception: " + exception->why + ")" : "");
      Worst& w = worst[k];
      ++w.views;
      if (pair.pipeline_ties_only && c.id_mismatches > 0)
        expect_pipeline_ties(frame_of(pair.reference), frame_of(pair.other), scene, camera, where,
                             w.ties);
      if (pair.edge_ties_only) {
        EXPECT_EQ(c.id_mismatches_off_edge, 0u)
            << where << ": mismatches farther than 1/128 pixel from every edge"
            << "\n(contract: " << pair.why << ")";
      }
      const VerdictFigures& f = verdict.figures;
      if (percent_judged && f.mismatch_percent() > w.mismatch_percent) {
        w.mismatch_percent = f.mismatch_percent();
        char text[96];
        std::snprintf(text, sizeof text, ", %llu of %llu covered samples (limit %.4g%%%s)",
                      (unsigned long long)f.id_mismatches, (unsigned long long)f.covered_samples,
                      limit, excepted ? ", an exception" : "");
        w.mismatch_view = describe(view) + text;
      }
      if (f.max_difference > w.colour) {
        w.colour = f.max_difference;
        w.colour_view = describe(view);
      }
      if (f.max_depth_difference > w.depth) {
        w.depth = f.max_depth_difference;
        w.depth_view = describe(view);
      }
    }
  }

  for (size_t k = 0; k < pairs.size(); ++k) {
    const Worst& w = worst[k];
    const std::string pair = pairs[k].reference + " vs " + pairs[k].other;
    std::printf(
        "[ worst    ] %s on %s at %dx%d, %d views: ids %.4f%% at %s; colour %.0f/255 at %s; "
        "depth %.3g at %s\n",
        pair.c_str(), source.c_str(), width, height, w.views, w.mismatch_percent,
        w.mismatch_view.c_str(), w.colour * 255.0,
        w.colour_view.empty() ? "-" : w.colour_view.c_str(), w.depth,
        w.depth_view.empty() ? "-" : w.depth_view.c_str());
    if (pairs[k].pipeline_ties_only) {
      std::string kinds;
      for (const auto& [tie, count] : w.ties)
        kinds +=
            (kinds.empty() ? "" : ", ") + std::to_string(count) + " " + std::string(to_string(tie));
      std::printf("[ ties     ] %s on %s: %s\n", pair.c_str(), source.c_str(),
                  kinds.empty() ? "no mismatches" : kinds.c_str());
    }
    RecordProperty(pair + " worst id mismatch percent", std::to_string(w.mismatch_percent));
    RecordProperty(pair + " worst view", w.mismatch_view);
    RecordProperty(pair + " worst colour difference /255", std::to_string(w.colour * 255.0));
    RecordProperty(pair + " worst relative depth difference", std::to_string(w.depth));
  }
}

std::string test_name(const ::testing::TestParamInfo<SceneCase>& info) {
  const std::string& source = info.param.source;
  std::string name = source.substr(source.find_last_of("/:") + 1);
  name = name.substr(0, name.find('.'));
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Scenes, Equivalence, ::testing::ValuesIn(scene_cases()), test_name);

// The table itself: every mode and both sample counts meet every scene, the fixed views are
// all there, and the near plane cuts the view made for it and not the outside one.
// The gl row of the table is there exactly where the build has gl/.
TEST(EquivalencePairs, HaveTheGlRowExactlyWhereGlIsBuilt) {
  const std::vector<PairContract> pairs = renderer_pairs();
  const auto loop_orders = std::find_if(pairs.begin(), pairs.end(), [](const PairContract& p) {
    return p.reference == "raycast:embree" && p.other == "raster:tiled";
  });
  ASSERT_NE(loop_orders, pairs.end());
  EXPECT_EQ(loop_orders->thresholds.max_mismatch_percent, 0.5) << "the default 0.5%, every view";
  EXPECT_EQ(loop_orders->thresholds.max_unexplained, 0u);
  EXPECT_EQ(loop_orders->mismatch_count_floor, 0u);
  const auto gl = std::find_if(pairs.begin(), pairs.end(),
                               [](const PairContract& p) { return p.other == "gl:llvmpipe"; });
#ifdef RVR_WITH_GL
  ASSERT_NE(gl, pairs.end());
  EXPECT_TRUE(gl->uncut_views_only && gl->edge_ties_only && gl->pipeline_ties_only);
  if (gl_rounds_vertices_alike()) {
    EXPECT_EQ(gl->thresholds.max_mismatch_percent, 0.0) << "ids identical, every view";
    EXPECT_EQ(gl->mismatch_count_floor, 0u);
  } else {
    EXPECT_EQ(gl->thresholds.max_mismatch_percent, 0.01) << "99.99% of covered samples";
    EXPECT_EQ(gl->mismatch_count_floor, 1u) << "where 10000 covered samples are not there";
  }
  EXPECT_TRUE(gl->exceptions.empty()) << "every view within the contract";
  EXPECT_EQ(gl->thresholds.max_unexplained, 0u);
  EXPECT_EQ(gl->thresholds.fail, Thresholds{}.fail) << "colour within 2/255, no excuse";
#else
  EXPECT_EQ(gl, pairs.end());
#endif
}

TEST(EquivalenceViews, CoverEveryModeBothCountsAndTheNearPlane) {
  const Scene scene = load_scene("gen:sphere?tris=500");
  const std::vector<View> views = views_of(scene, kWidth, kHeight, kRandomViews, 1);
  ASSERT_GE(views.size(), size_t(kRandomViews) + 7);
  std::map<std::pair<ShadingMode, int>, int> seen;
  std::map<std::string, const View*> by_name;
  for (const View& v : views) {
    ++seen[{v.mode, v.spp}];
    by_name[v.name] = &v;
  }
  for (const char* mode_name : {"flat", "gouraud", "phong", "normal", "depth", "id", "barycentric"})
    for (int spp : {1, 4})
      EXPECT_GT((seen[{*parse_shading_mode(mode_name), spp}]), 0) << mode_name << " spp " << spp;
  for (const char* name : {"scene camera", "outside", "inside", "grazing xz", "grazing xy",
                           "grazing yz", "near plane cuts", "random 19"})
    EXPECT_TRUE(by_name.count(name)) << name;
  EXPECT_TRUE(by_name["near plane cuts"]->near_plane_cuts);
  EXPECT_FALSE(by_name["outside"]->near_plane_cuts);
  EXPECT_EQ(views_of(scene, kWidth, kHeight, kRandomViews, 1)[10].camera.eye, views[10].camera.eye)
      << "seeded: the same views every run";
}

// A view a clean clone drew when the random views were seeded from the scene's path: the
// Cornell box's walls nearly edge-on at 128x96, spp 4, where raster:tiled interpolated depth
// on its snapped triangles 1.64% off raycast:embree's (and gl:llvmpipe's, which agreed with
// it) and barycentrics 13/255 off. Interpolated on the unsnapped triangles (raster/unsnapped.h)
// it is within the suite's 1% and 2/255, with no excuse.
TEST(EquivalenceFoundViews, CornellBoxWallsNearlyEdgeOn) {
  Scene scene = load_scene(RVR_SOURCE_DIR "/scenes/cornell_box.json");
  scene.camera.eye = {748.375366f, 1414.46826f, 561.577881f};
  scene.camera.target = {284.117126f, 416.830078f, 258.522827f};
  scene.camera.up = {0.642536581f, -0.540619135f, -0.543026268f};
  scene.camera.fov_y_degrees = 84.5073776f;
  scene.camera.near = 4.80370188f;
  scene.camera.far = 3191.40112f;
  RenderSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  settings.spp = 4;
  settings.shading = ShadingMode::Barycentric;
  const Camera camera = make_camera(scene, settings);
  const RendererRegistry registry = all_renderers();
  Stats stats;
  const Frame raster = registry.create("raster:tiled")->render(scene, settings, stats);
  std::vector<std::string> references = {"raycast:embree"};
#ifdef RVR_WITH_GL
  references.push_back("gl:llvmpipe");
#endif
  for (const std::string& reference : references) {
    const Frame frame = registry.create(reference)->render(scene, settings, stats);
    const FrameComparison c = compare_frames(frame, raster, scene, camera);
    const Verdict verdict = judge(c, Thresholds{});  // rvr compare's defaults: 1%, 2/255
    EXPECT_NE(verdict.level, VerdictLevel::Fail) << reference << ": " << verdict.line();
    EXPECT_LT(verdict.figures.max_depth_difference, 1e-3) << reference;
    std::printf("[ found    ] %s vs raster:tiled: depth %.3g, colour %.0f/255\n", reference.c_str(),
                verdict.figures.max_depth_difference, verdict.figures.max_difference * 255.0);
  }
}

}  // namespace
}  // namespace rvr::equivalence

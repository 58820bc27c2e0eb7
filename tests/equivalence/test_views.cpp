// The equivalence suite: every pair of renderer_pairs() on every view of every scene
// (tests/equivalence/equivalence_cases.h), judged by the verdict `rvr compare` gives
// (common/verdict.h), and for a pair with pooled_mismatch_percent or
// excuse_reference_snapping by those figures too. Each scene is its own test; each prints,
// per pair, its worst view by the share of covered samples that see another triangle, the
// largest colour and depth differences where the ids agree, and where pooled, the pooled
// share and the samples excused as the reference's snapping.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include "app/renderers.h"
#include "common/compare.h"
#include "common/scene_loader.h"
#include "common/shading.h"
#include "tests/equivalence/equivalence_cases.h"
#include "tests/equivalence/snapped_colour.h"

namespace rvr::equivalence {
namespace {

constexpr int kWidth = 128, kHeight = 96;
constexpr int kRandomViews = 20;

// The worst of one pair over the views of one scene.
struct Worst {
  double mismatch_percent = -1.0;
  std::string mismatch_view;
  double colour = 0.0, depth = 0.0;  // colour in [0, 1] of 8-bit steps; depth relative
  std::string colour_view, depth_view;
  int views = 0;
  uint64_t covered = 0, id_mismatches = 0;  // summed over the views, for the pooled share
  uint64_t reference_snapped = 0;           // samples excused (excuse_reference_snapping)
  int colour_besides = 0;                   // 8-bit steps on the other id-equal samples
  std::string colour_besides_view;
  double pooled_percent() const {
    return covered ? 100.0 * double(id_mismatches) / double(covered) : 0.0;
  }
};

std::string describe(const View& v) {
  const CameraParams& p = v.camera;
  char text[256];
  std::snprintf(text, sizeof text,
                "%s (spp %d, %s; eye (%g, %g, %g) target (%g, %g, %g) fov %g near %g far %g)",
                v.name.c_str(), v.spp, std::string(to_string(v.mode)).c_str(), p.eye.x, p.eye.y,
                p.eye.z, p.target.x, p.target.y, p.target.z, p.fov_y_degrees, p.near, p.far);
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

class Equivalence : public ::testing::TestWithParam<std::string> {};

TEST_P(Equivalence, EveryPairKeepsItsContractOnEveryView) {
  const std::string source = GetParam();
  Scene scene = load_scene(source);
  const RendererRegistry registry = all_renderers();
  const std::vector<PairContract> pairs = renderer_pairs();
  const std::vector<View> views = views_of(scene, kWidth, kHeight, kRandomViews, seed_of(source));
  std::vector<Worst> worst(pairs.size());

  for (const View& view : views) {
    scene.camera = view.camera;
    RenderSettings settings;
    settings.width = kWidth;
    settings.height = kHeight;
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
      Thresholds thresholds =
          view.mode == ShadingMode::Barycentric ? pair.barycentric_thresholds : pair.thresholds;
      const bool percent_judged =
          double(c.covered) >= kMinCoveredShareForPercent * double(c.samples);
      if (!percent_judged || pair.pooled_mismatch_percent) thresholds.max_mismatch_percent = 100.0;
      const Verdict verdict = judge(c, thresholds);
      EXPECT_NE(verdict.level, VerdictLevel::Fail)
          << pair.reference << " vs " << pair.other << " on " << source << ", " << describe(view)
          << ": " << verdict.line() << "\n(contract: " << pair.why << ")";
      Worst& w = worst[k];
      ++w.views;
      w.covered += c.covered;
      w.id_mismatches += c.id_mismatches;
      if (pair.excuse_reference_snapping) {
        const SnappedColour sc = snapped_colour(frame_of(pair.reference), frame_of(pair.other),
                                                scene, camera, view.mode);
        EXPECT_LE(sc.largest_besides, 2)
            << pair.reference << " vs " << pair.other << " on " << source << ", " << describe(view)
            << ": colours of id-equal samples differ by " << sc.largest_besides
            << "/255, and not by " << pair.reference << "'s snapped barycentrics";
        w.reference_snapped += sc.reference_snapped;
        if (sc.largest_besides > w.colour_besides) {
          w.colour_besides = sc.largest_besides;
          w.colour_besides_view = describe(view);
        }
      }
      const VerdictFigures& f = verdict.figures;
      if (percent_judged && f.mismatch_percent() > w.mismatch_percent) {
        w.mismatch_percent = f.mismatch_percent();
        w.mismatch_view = describe(view) + ", " + std::to_string(f.id_mismatches) + " of " +
                          std::to_string(f.covered_samples) + " covered samples";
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
        "[ worst    ] %s on %s, %d views: ids %.4f%% at %s; colour %.0f/255 at %s; depth %.3g "
        "at %s\n",
        pair.c_str(), source.c_str(), w.views, w.mismatch_percent, w.mismatch_view.c_str(),
        w.colour * 255.0, w.colour_view.empty() ? "-" : w.colour_view.c_str(), w.depth,
        w.depth_view.empty() ? "-" : w.depth_view.c_str());
    if (pairs[k].pooled_mismatch_percent) {
      std::printf(
          "[ pooled   ] %s on %s, %d views: ids differ on %llu of %llu covered samples "
          "(%.5f%%, limit %g%%)\n",
          pair.c_str(), source.c_str(), w.views, (unsigned long long)w.id_mismatches,
          (unsigned long long)w.covered, w.pooled_percent(),
          pairs[k].thresholds.max_mismatch_percent);
      EXPECT_LE(w.pooled_percent(), pairs[k].thresholds.max_mismatch_percent)
          << pair << " on " << source << ": pooled over " << w.views << " views"
          << "\n(contract: " << pairs[k].why << ")";
      RecordProperty(pair + " pooled id mismatch percent", std::to_string(w.pooled_percent()));
    }
    if (pairs[k].excuse_reference_snapping) {
      std::printf(
          "[ snapped  ] %s on %s: %llu samples over 2/255 from %s's snapped "
          "barycentrics; besides those %d/255 at %s\n",
          pair.c_str(), source.c_str(), (unsigned long long)w.reference_snapped,
          pairs[k].reference.c_str(), w.colour_besides,
          w.colour_besides_view.empty() ? "-" : w.colour_besides_view.c_str());
      RecordProperty(pair + " samples excused as snapped", std::to_string(w.reference_snapped));
    }
    RecordProperty(pair + " worst id mismatch percent", std::to_string(w.mismatch_percent));
    RecordProperty(pair + " worst view", w.mismatch_view);
    RecordProperty(pair + " worst colour difference /255", std::to_string(w.colour * 255.0));
    RecordProperty(pair + " worst relative depth difference", std::to_string(w.depth));
  }
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param.substr(info.param.find_last_of("/:") + 1);
  name = name.substr(0, name.find('.'));
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Scenes, Equivalence, ::testing::ValuesIn(scene_sources()), test_name);

// The table itself: every mode and both sample counts meet every scene, the fixed views are
// all there, and the near plane cuts the view made for it and not the outside one.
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

}  // namespace
}  // namespace rvr::equivalence

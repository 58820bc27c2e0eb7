// SPDX-License-Identifier: Apache-2.0
// What Frame::cost counts per sample (common/render/cost_measure.h), on cases counted by hand and,
// on whole scenes, summing to the counter of the same name for every renderer and measure.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "app/cli/renderers.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "raster/fixed_point.h"
#include "raster/fragment.h"
#include "raster/setup.h"
#include "raster/tiled/batched_shading.h"
#include "raster/tiled/tile_rasterizer.h"
#include "raster/traverse.h"
#include "raster/zbuffer.h"

namespace rvr {
namespace {

// ---- by hand: one triangle, one traversal, edge-function evaluations per sample ----------

int32_t fx(double pixels) { return int32_t(std::lround(pixels * raster::kSubpixelScale)); }

// The triangle (1.5, 1.5), (5.5, 1.5), (1.5, 5.5) on a 10 x 8 screen, its edges through
// sample centres; its box is pixels [1, 5] x [1, 5]:
//
//      0 1 2 3 4 5 6 7 8 9
//    0 . . . . . . . . . .
//    1 . # # # # / . . . .        # inside or on the top or left edge
//    2 . # # # / . . . . .        / on the hypotenuse, a right edge: out
//    3 . # # / . . . . . .        . outside
//    4 . # / . . . . . . .
//    5 . / . . . . . . . .
//    6 . . . . . . . . . .
struct OneTriangle {
  static constexpr int kWidth = 10, kHeight = 8;
  raster::SetupTriangle t;
  OneTriangle() {
    const int32_t x[3] = {fx(1.5), fx(5.5), fx(1.5)}, y[3] = {fx(1.5), fx(1.5), fx(5.5)};
    const float inv_w[3] = {1, 1, 1};
    EXPECT_TRUE(raster::setup_triangle(x, y, inv_w, nullptr, kWidth, kHeight, 0, 0, t));
  }
  // Frame::cost after one traversal, counting `measure`; counters out.
  std::vector<uint32_t> cost(raster::Traversal traversal, CostMeasure measure,
                             raster::RasterCounters& counters) const {
    Frame frame = Frame::allocate(kWidth, kHeight, 1, glm::vec3(0.0f), true, nullptr);
    raster::ZBuffer zbuffer(frame.depth.data());
    std::vector<glm::vec2> bary(frame.sample_count());
    ShadingContext shading;
    raster::FrameTargets targets{&frame, &zbuffer, bary.data(), &shading, true, true, measure};
    raster::TeachingWriter writer(targets, counters);
    raster::BatchView batch;
    writer.begin(t, batch, nullptr);
    raster::traverse(traversal, t, make_sample_grid(), writer);
    return {frame.cost.begin(), frame.cost.end()};
  }
  static raster::SampleGrid make_sample_grid() {
    return raster::make_sample_grid(kWidth, kHeight, 1);
  }
  static bool in_box(int x, int y) { return x >= 1 && x <= 5 && y >= 1 && y <= 5; }
  static bool inside(int x, int y) { return in_box(x, y) && x + y < 6; }
};

uint64_t sum(const std::vector<uint32_t>& v) {
  return std::accumulate(v.begin(), v.end(), uint64_t(0));
}

TEST(CostCounts, FullEvaluatesEdgesAtEveryPixelOfTheScreen) {
  OneTriangle one;
  ASSERT_EQ(one.t.x_lo, 1);
  ASSERT_EQ(one.t.x_hi, 5);
  raster::RasterCounters counters;
  const auto cost = one.cost(raster::Traversal::Full, CostMeasure::Edges, counters);
  for (uint32_t c : cost) EXPECT_EQ(c, 3u) << "three edge functions at every sample";
  EXPECT_EQ(sum(cost), counters.edge_evaluations);
  EXPECT_EQ(counters.edge_evaluations, 3u * 10 * 8);
}

TEST(CostCounts, BoundingBoxEvaluatesEdgesOnlyInsideTheBox) {
  OneTriangle one;
  raster::RasterCounters counters;
  const auto cost = one.cost(raster::Traversal::BoundingBox, CostMeasure::Edges, counters);
  for (int y = 0; y < OneTriangle::kHeight; ++y)
    for (int x = 0; x < OneTriangle::kWidth; ++x)
      EXPECT_EQ(cost[size_t(y) * OneTriangle::kWidth + x], OneTriangle::in_box(x, y) ? 3u : 0u)
          << x << "," << y;
  EXPECT_EQ(sum(cost), 3u * 25);
  EXPECT_EQ(sum(cost), counters.edge_evaluations);
}

TEST(CostCounts, ScanlineEvaluatesSpansAndOneSetupPerRow) {
  OneTriangle one;
  raster::RasterCounters counters;
  const auto cost = one.cost(raster::Traversal::Scanline, CostMeasure::Edges, counters);
  for (int y = 0; y < OneTriangle::kHeight; ++y)
    for (int x = 0; x < OneTriangle::kWidth; ++x) {
      // the span's samples, 3 each; each box row's setup, 3 more, at the box's left column
      const uint32_t expected =
          (OneTriangle::inside(x, y) ? 3u : 0u) + (x == 1 && y >= 1 && y <= 5 ? 3u : 0u);
      EXPECT_EQ(cost[size_t(y) * OneTriangle::kWidth + x], expected) << x << "," << y;
    }
  EXPECT_EQ(sum(cost), 3u * (10 + 5));  // 10 samples inside, 5 rows
  EXPECT_EQ(sum(cost), counters.edge_evaluations);
}

TEST(CostCounts, DepthTestsAndShadingCountTheCoveredSamples) {
  OneTriangle one;
  for (const CostMeasure m : {CostMeasure::DepthTests, CostMeasure::Shaded}) {
    raster::RasterCounters counters;
    const auto cost = one.cost(raster::Traversal::BoundingBox, m, counters);
    // deferred targets: the visibility pass, not the traversal, does the shading
    const bool counted = m == CostMeasure::DepthTests;
    for (int y = 0; y < OneTriangle::kHeight; ++y)
      for (int x = 0; x < OneTriangle::kWidth; ++x)
        EXPECT_EQ(cost[size_t(y) * OneTriangle::kWidth + x],
                  counted && OneTriangle::inside(x, y) ? 1u : 0u)
            << to_string(m) << " " << x << "," << y;
  }
}

// One triangle drawn into one tile by raster:tiled's tile rasterizer, the cost counting edge
// evaluations: Frame::cost and the counters after it.
struct TiledDraw {
  Frame frame;
  raster::RasterCounters counters;
  TiledDraw(const raster::SetupTriangle& t, const raster::tiled::Rect& tile, int width, int height,
            int spp)
      : frame(Frame::allocate(width, height, spp, glm::vec3(0.0f), true, nullptr)) {
    raster::ZBuffer zbuffer(frame.depth.data());
    std::vector<glm::vec2> bary(frame.sample_count());
    ShadingContext shading;
    raster::FrameTargets targets{&frame, &zbuffer, bary.data(), &shading};
    targets.cost_measure = CostMeasure::Edges;
    raster::tiled::DepthOnlyWriter writer(targets, counters);
    raster::BatchView batch;
    writer.begin(t, batch, nullptr);
    const raster::SampleGrid grid = raster::make_sample_grid(width, height, spp);
    raster::tiled::TileRasterizer<raster::tiled::DepthOnlyWriter> rasterizer(grid, 32, writer);
    rasterizer.draw(t, tile);
  }
  std::vector<uint32_t> cost() const { return {frame.cost.begin(), frame.cost.end()}; }
};

// raster:tiled draws 64x64 tiles on several threads, each tile's samples by one thread:
// its cost view must book every edge test inside the tile being drawn. A triangle at most 8
// pixels wide tests a whole 8-lane row; where the row runs past the tile, those lanes were
// booked to the next tile's pixels, which another thread may be drawing (a lost update: a
// flaky EveryRasterMeasureSumsToItsCounter).
TEST(CostCounts, TiledBooksEveryEdgeTestInsideTheTileItDraws) {
  constexpr int kWidth = 128, kHeight = 8;
  const raster::tiled::Rect tile{0, 0, 64, kHeight};
  // pixels [58, 62] x [1, 5]: 5 wide, so one vector per row, lanes 58 to 65
  const int32_t x[3] = {fx(58.5), fx(62.5), fx(58.5)}, y[3] = {fx(1.5), fx(1.5), fx(5.5)};
  const float inv_w[3] = {1, 1, 1};
  raster::SetupTriangle t;
  ASSERT_TRUE(raster::setup_triangle(x, y, inv_w, nullptr, kWidth, kHeight, 0, 0, t));
  const TiledDraw draw(t, tile, kWidth, kHeight, 1);
  const Frame& frame = draw.frame;
  for (int py = 0; py < kHeight; ++py)
    for (int px = tile.x1; px < kWidth; ++px)
      EXPECT_EQ(frame.cost[frame.index(px, py)], 0u)
          << "booked outside the tile: " << px << "," << py;
  // lanes 64 and 65 are booked to the row's first lanes, 58 and 59, not all to column 63
  for (int py = 1; py <= 5; ++py) {
    EXPECT_EQ(frame.cost[frame.index(63, py)], 3u) << "row " << py;
    EXPECT_EQ(frame.cost[frame.index(58, py)], 6u) << "row " << py;
  }
  EXPECT_EQ(sum(draw.cost()), draw.counters.edge_evaluations);
  EXPECT_GT(draw.counters.covered, 0u);
}

// raster:tiled's hierarchical descent tests a block at its corners: six edge values for the
// whole block. The cost view spreads them over the block's samples, one each, instead of
// booking all six to one corner pixel (a grid of dots that set the colour scale).
TEST(CostCounts, TiledSpreadsABlockTestOverTheBlocksSamples) {
  constexpr int kSide = 64;
  const raster::tiled::Rect tile{0, 0, kSide, kSide};
  // far beyond the tile on every side: the tile is trivially accepted by its corner test
  const int32_t x[3] = {fx(-200), fx(400), fx(-200)}, y[3] = {fx(-200), fx(-200), fx(400)};
  const float inv_w[3] = {1, 1, 1};
  raster::SetupTriangle t;
  ASSERT_TRUE(raster::setup_triangle(x, y, inv_w, nullptr, kSide, kSide, 0, 0, t));
  for (int spp : {1, 4}) {
    const TiledDraw draw(t, tile, kSide, kSide, spp);
    const raster::RasterCounters& counters = draw.counters;
    EXPECT_EQ(counters.covered, uint64_t(kSide) * kSide * uint64_t(spp)) << "every sample";
    EXPECT_EQ(counters.edge_evaluations, 6u) << "one corner test, the tile's, and no lanes";
    const std::vector<uint32_t> cost = draw.cost();
    EXPECT_EQ(sum(cost), counters.edge_evaluations);
    EXPECT_EQ(*std::max_element(cost.begin(), cost.end()), 1u)
        << "no sample carries the whole block's test";
    EXPECT_EQ(std::count(cost.begin(), cost.end(), 1u), 6) << "spp " << spp;
  }
}

// ---- whole renderers: the cost sums to its counter ---------------------------------------

RenderSettings sized(int width, int height, int spp = 1) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.spp = spp;
  return s;
}

uint64_t render_cost(std::string_view renderer, const Scene& scene, RenderSettings settings,
                     CostMeasure measure, Stats& stats, Frame* out = nullptr) {
  settings.collect_cost = true;
  settings.cost_measure = measure;
  settings.shading = ShadingMode::Flat;
  Frame frame = all_renderers().create(renderer)->render(scene, settings, stats);
  EXPECT_EQ(frame.cost.size(), frame.sample_count());
  const uint64_t total = std::accumulate(frame.cost.begin(), frame.cost.end(), uint64_t(0));
  if (out) *out = std::move(frame);
  return total;
}

TEST(CostCounts, EveryRasterMeasureSumsToItsCounter) {
  const Scene scene = load_scene("gen:sphere?tris=3000");
  for (int spp : {1, 4})
    for (const char* r : {"raster:full", "raster:bbox", "raster:scanline", "raster:tiled"})
      for (const CostMeasure m : {CostMeasure::DepthTests, CostMeasure::Shaded, CostMeasure::Edges})
        for (bool deferred : {false, true}) {
          RenderSettings s;
          s.width = 93;  // not a multiple of a tile or block: lanes fall off the screen
          s.height = 61;
          s.spp = spp;
          s.deferred = deferred;
          Stats stats;
          const uint64_t total = render_cost(r, scene, s, m, stats);
          EXPECT_EQ(total, stats.count(counter_of(m)))
              << r << " " << to_string(m) << " spp " << spp << (deferred ? " deferred" : "");
          EXPECT_GT(total, 0u);
        }
}

TEST(CostCounts, OverdrawIsShadedForwardButNotDeferred) {
  // three screen-filling layers: three depth tests per sample; front to back or back to
  // front, forward shading shades every layer that passes, deferred exactly one
  const Scene scene = load_scene("gen:stack?layers=3");
  RenderSettings s = sized(32, 24);
  for (const char* r : {"raster:bbox", "raster:tiled"}) {
    Stats a, b, c;
    Frame depth, forward, deferred;
    render_cost(r, scene, s, CostMeasure::DepthTests, a, &depth);
    render_cost(r, scene, s, CostMeasure::Shaded, b, &forward);
    s.deferred = true;
    render_cost(r, scene, s, CostMeasure::Shaded, c, &deferred);
    s.deferred = false;
    for (size_t i = 0; i < depth.cost.size(); ++i) {
      ASSERT_EQ(depth.cost[i], 3u) << r << " sample " << i;
      ASSERT_EQ(forward.cost[i], uint32_t(b.count(counter::kShadedSamples) / depth.cost.size()));
      ASSERT_EQ(deferred.cost[i], 1u) << r << " sample " << i;
    }
  }
}

TEST(CostCounts, BruteForceTestsEveryTriangleAtEverySample) {
  const Scene scene = load_scene("gen:sphere?tris=200");
  RenderSettings s = sized(20, 10);
  Stats stats;
  Frame frame;
  render_cost("raycast:brute", scene, s, CostMeasure::Default, stats, &frame);
  for (uint32_t c : frame.cost) ASSERT_EQ(c, scene.mesh.triangle_count());
}

TEST(CostCounts, GridCountsTestsOrCellsAndEachSumsToItsCounter) {
  const Scene scene = load_scene("gen:sphere?tris=2000");
  RenderSettings s = sized(40, 30, 4);
  for (const CostMeasure m : {CostMeasure::RayTriangleTests, CostMeasure::GridCells}) {
    Stats stats;
    const uint64_t total = render_cost("raycast:grid", scene, s, m, stats);
    EXPECT_EQ(total, stats.count(counter_of(m))) << to_string(m);
  }
}

TEST(CostCounts, EmbreeTimesWholeTiles) {
  const Scene scene = load_scene("gen:sphere?tris=2000");
  RenderSettings s = sized(40, 20);  // tiles of 16: two whole, one of 8 pixels across
  Stats stats;
  Frame frame;
  render_cost("raycast:embree", scene, s, CostMeasure::Default, stats, &frame);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      ASSERT_EQ(frame.cost[frame.index(x, y)], frame.cost[frame.index(x / 16 * 16, y / 16 * 16)])
          << "one share for every sample of a tile: " << x << "," << y;
}

TEST(CostCounts, AMeasureARendererCannotCountIsRefused) {
  const Scene scene = load_scene("gen:sphere?tris=100");
  RenderSettings s = sized(8, 8);
  Stats stats;
  EXPECT_THROW(render_cost("raycast:brute", scene, s, CostMeasure::GridCells, stats), InputError);
  EXPECT_THROW(render_cost("raycast:embree", scene, s, CostMeasure::Edges, stats), InputError);
  EXPECT_THROW(render_cost("raster:tiled", scene, s, CostMeasure::RayTriangleTests, stats),
               InputError);
  EXPECT_THROW(parse_cost_measure("joules"), InputError);
  EXPECT_EQ(parse_cost_measure("edges"), CostMeasure::Edges);
}

}  // namespace
}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
#pragma once
// What happens to one covered sample, in every variant alike: perspective-correct
// interpolation on the unsnapped triangle from the exact integer edge values
// (raster/unsnapped.h), the depth test, then forward shading
// (default) or a write to the visibility buffer (deferred). Traversal variants only decide
// WHICH samples are covered; they all end here, which keeps their output bit-identical.
#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>

#include "common/frame/frame.h"
#include "common/render/cost_measure.h"
#include "common/render/counter_fields.h"
#include "common/scene/scene.h"
#include "common/shading/shading.h"
#include "raster/batch.h"
#include "raster/fixed_point.h"
#include "raster/setup.h"
#include "raster/unsnapped.h"
#include "raster/zbuffer.h"

namespace rvr::raster {

// The sample lattice of the frame: spp samples per pixel at fixed offsets.
struct SampleGrid {
  int width = 0, height = 0, spp = 1;
  int32_t offset_x[16] = {}, offset_y[16] = {};  // sample offsets in fixed units (1/256 px)
};
SampleGrid make_sample_grid(int width, int height, int spp);

// The sample's position in fixed point.
inline int64_t sample_x(const SampleGrid& g, int x, int s) {
  return int64_t(x) * kSubpixelScale + g.offset_x[s];
}
inline int64_t sample_y(const SampleGrid& g, int y, int s) {
  return int64_t(y) * kSubpixelScale + g.offset_y[s];
}
// Index of sample s of pixel (x, y) in the Frame (pixel-major, common/frame/frame.h).
inline size_t grid_index(const SampleGrid& g, int x, int y, int s) {
  return (size_t(y) * size_t(g.width) + size_t(x)) * size_t(g.spp) + size_t(s);
}

// Per-thread counters, padded to a cache line so threads never share one.
struct alignas(64) RasterCounters {
  uint64_t edge_evaluations = 0;  // edge function values computed (3 per sample tested)
  uint64_t covered = 0;           // samples inside a triangle (fragments)
  uint64_t passed = 0;            // depth tests passed
  uint64_t failed = 0;            // depth tests failed
  uint64_t shaded = 0;            // samples shaded
  static constexpr auto fields() {
    using F = CounterField<RasterCounters>;
    return std::array{F{&RasterCounters::edge_evaluations, counter::kEdgeFunctionEvaluations},
                      F{&RasterCounters::covered, counter::kSamplesCovered},
                      F{&RasterCounters::passed, counter::kDepthTestsPassed},
                      F{&RasterCounters::failed, counter::kDepthTestsFailed},
                      F{&RasterCounters::shaded, counter::kShadedSamples}};
  }
};

// Interpolated values at a sample: the unsnapped triangle's plane equations at it. Its
// barycentrics, in units of the snapped area, are l_i = sum_j m_ij e_j (raster/unsnapped.h);
// with q_i = l_i / w_i (taken directly: q_i = sum_j q_ij e_j) an attribute u interpolates
// perspective-correctly as sum(q_i u_i) / sum(q_i), and the view depth is
// sum(l_i) / sum(q_i) = area / sum(q_i). A covered sample may lie just outside the unsnapped
// triangle (by less than the snap): there the planes extrapolate, as a pipeline's do
// (llvmpipe's, and the ray through the sample meets the triangle's plane there too), with
// sum(q_i) kept >= UnsnappedWeights::least_sum_q, so that a sliver seen edge-on cannot
// extrapolate past its plane's horizon. One expression, in float, for every variant: the e_j
// are exact integers, so every variant computes the same bits (raster:tiled's SIMD lanes
// too, TileRasterizer::interpolate_lanes).
struct Fragment {
  float q0, q1, q2;  // l_i / w_i
  float inv_sum;     // 1 / sum(q_i), or 1 / least_sum_q where that is more
  float depth;       // view depth
};

// Step 1 for n adjacent samples in lanes (raster:tiled's rows of fully covered blocks): lane i
// is the Fragment of the run's sample i, by the same operations as interpolate_depth.
template <int n>
struct FragmentRun {
  float q0[n], q1[n], q2[n], inv_sum[n], depth[n];
  Fragment operator[](int i) const { return {q0[i], q1[i], q2[i], inv_sum[i], depth[i]}; }
};

// Step 1, what the depth test needs.
inline Fragment interpolate_depth(const UnsnappedWeights& w, int64_t e0, int64_t e1, int64_t e2) {
  const float f0 = float(e0), f1 = float(e1), f2 = float(e2);
  Fragment f;
  f.q0 = (w.q[0][0] * f0 + w.q[0][1] * f1) + w.q[0][2] * f2;
  f.q1 = (w.q[1][0] * f0 + w.q[1][1] * f1) + w.q[1][2] * f2;
  f.q2 = (w.q[2][0] * f0 + w.q[2][1] * f1) + w.q[2][2] * f2;
  const float sum_q = f.q0 + f.q1 + f.q2;
  f.inv_sum = 1.0f / (sum_q > w.least_sum_q ? sum_q : w.least_sum_q);
  f.depth = w.area * f.inv_sum;
  return f;
}
// Step 2, only for fragments that pass: the source triangle's barycentrics b1, b2, as
// sum(q_i b_i) / sum(q_i) with b_i the source's barycentrics at the setup's vertex i. For the
// source itself they are 0 or 1, so the sum is one q, taken directly. `clipped`: the table a
// clipped piece's source indexes (SetupTriangle::source).
inline glm::vec2 interpolate_barycentrics(const SetupTriangle& t, const Fragment& f,
                                          const ClipBarycentrics* clipped) {
  if (t.source == kSourceInOrder) return {f.q1 * f.inv_sum, f.q2 * f.inv_sum};
  if (t.source == kSourceSwapped) return {f.q2 * f.inv_sum, f.q1 * f.inv_sum};
  assert(clipped && "a clipped piece comes with its table");
  const ClipBarycentrics& p = clipped[t.source - kSourceClipped];
  return {(f.q0 * p.b1[0] + f.q1 * p.b1[1] + f.q2 * p.b1[2]) * f.inv_sum,
          (f.q0 * p.b2[0] + f.q1 * p.b2[1] + f.q2 * p.b2[2]) * f.inv_sum};
}

// Everything fragments write into, shared by all threads (each sample belongs to one tile,
// hence to one thread at a time).
struct FrameTargets {
  Frame* frame = nullptr;
  ZBuffer* zbuffer = nullptr;
  glm::vec2* barycentrics = nullptr;  // deferred: the visibility buffer's (b1, b2)
  const ShadingContext* shading = nullptr;
  bool depth_test = true;  // false only for tests: every fragment is written, last wins
  bool deferred = false;
  CostMeasure cost_measure = CostMeasure::DepthTests;  // what frame->cost counts, if kept
};

// What a writer does with a fragment that passed the depth test, under forward shading: a
// policy with begin(triangle, batch), shade(sample, hit) and flush().
//   ShadeEachFragment (below): shade() now and store the colour; the teaching variants.
//   tiled::ShadeInBatches (raster/tiled/batched_shading.h): kShadeLanes at a time through
//     common/shading/shade_batch.h; raster:tiled. Both give shade()'s bits.
// The current triangle's attributes, fetched from its batch when a fragment first needs them.
class TriangleAttributes {
 public:
  void begin(const SetupTriangle& t, const BatchView& batch) {
    triangle_ = &t;
    batch_ = &batch;
    fetched_ = false;
  }
  const BatchView& batch() const { return *batch_; }
  const Triangle& get() {
    if (!fetched_) {
      attributes_ = batch_->attributes(triangle_->local);
      fetched_ = true;
    }
    return attributes_;
  }

 private:
  const SetupTriangle* triangle_ = nullptr;
  const BatchView* batch_ = nullptr;
  Triangle attributes_;
  bool fetched_ = false;
};

class ShadeEachFragment {
 public:
  explicit ShadeEachFragment(const FrameTargets& targets) : targets_(targets) {}
  void begin(const SetupTriangle& t, const BatchView& batch) { triangle_.begin(t, batch); }
  void shade(size_t sample, const Hit& hit) {
    targets_.frame->store(sample, hit, rvr::shade(*targets_.shading, triangle_.get(), hit));
  }
  void flush() {}

 private:
  const FrameTargets& targets_;
  TriangleAttributes triangle_;
};

// Writes the fragments of one triangle after another (begin() names the triangle): the
// depth test, then the shading policy or, deferred, the visibility buffer. Inline and
// non-virtual: called per sample.
template <class Shading>
class FragmentWriter {
 public:
  FragmentWriter(const FrameTargets& targets, RasterCounters& counters)
      : targets_(targets),
        counters_(counters),
        depth_cost_(cost_of(targets, CostMeasure::DepthTests)),
        shaded_cost_(cost_of(targets, CostMeasure::Shaded)),
        edge_cost_(cost_of(targets, CostMeasure::Edges)),
        shading_(targets) {}
  FragmentWriter(const FragmentWriter&) = delete;
  FragmentWriter& operator=(const FragmentWriter&) = delete;

  // `clipped`: the table that t.source indexes where t is a clipped piece.
  void begin(const SetupTriangle& t, const BatchView& batch, const ClipBarycentrics* clipped) {
    triangle_ = &t;
    clipped_ = clipped;
    weights_ready_ = false;
    shading_.begin(t, batch);
  }
  // The current triangle's interpolation weights (raster:tiled's lanes broadcast them), made
  // when its first covered sample asks: most triangles of a dense mesh cover no sample of a
  // tile they are binned to (a 4M-triangle sphere at 1080p: two in three).
  const UnsnappedWeights& weights() {
    if (!weights_ready_) {
      weights_ = unsnapped_weights(*triangle_);
      weights_ready_ = true;
    }
    return weights_;
  }

  // Always inlined: called per sample from the traversals' inner loops, which the compiler
  // would otherwise leave calling it once they grow past its inlining budget.
  [[gnu::always_inline]] void fragment(size_t sample, int64_t e0, int64_t e1, int64_t e2) {
    fragment(sample, interpolate_depth(weights(), e0, e1, e2));
  }

  // The same, with step 1 of the interpolation done by the caller (raster:tiled does it for
  // 8 samples at once with the same float operations, hence the same bits).
  [[gnu::always_inline]] void fragment(size_t sample, const Fragment& f) {
    ++counters_.covered;
    if (depth_cost_) ++depth_cost_[sample];  // fragments: overdraw and watertightness tests
    // the depth test: nearer than what the z-buffer holds, or hidden
    if (targets_.depth_test && !targets_.zbuffer->test_and_set(sample, f.depth)) {
      ++counters_.failed;  // something nearer (or as near and earlier) is there
      return;
    }
    ++counters_.passed;
    const glm::vec2 b = interpolate_barycentrics(*triangle_, f, clipped_);
    const Hit hit{triangle_->id, b.x, b.y, f.depth};
    if (targets_.deferred) {
      // Visibility buffer: remember the hit, shade once per sample after all triangles.
      targets_.frame->triangle[sample] = hit.triangle;
      targets_.frame->depth[sample] = hit.depth;
      targets_.barycentrics[sample] = {hit.b1, hit.b2};
      return;
    }
    // Forward shading: every passing fragment is shaded, so overdraw costs shading.
    ++counters_.shaded;
    if (shaded_cost_) ++shaded_cost_[sample];
    shading_.shade(sample, hit);
  }

  // fragment() for the n adjacent samples first, first + 1, ... (a row of covered samples,
  // one per pixel), step 1 done by the caller: the depth test, barycentrics and the shading
  // policy's shade_run in lane loops over the run, the compiler's vectors. Where something is
  // kept per sample (a cost view, deferred shading, no depth test) or the triangle is a
  // clipped piece (its barycentrics come from a table), sample by sample.
  template <int n>
  [[gnu::always_inline]] void fragment_run(size_t first, const FragmentRun<n>& f) {
    if (depth_cost_ || shaded_cost_ || !targets_.depth_test || targets_.deferred ||
        triangle_->source >= kSourceClipped) {
      for (int i = 0; i < n; ++i) fragment(first + size_t(i), f[i]);
      return;
    }
    int32_t passed[n];
    const int count = targets_.zbuffer->test_and_set_run(first, f.depth, passed);
    counters_.covered += n;
    counters_.passed += uint64_t(count);
    counters_.failed += uint64_t(n - count);
    counters_.shaded += uint64_t(count);
    if (count == 0) return;
    const bool swapped = triangle_->source == kSourceSwapped;
    float b1[n], b2[n];
    // interpolate_barycentrics' two cases of the source itself, as selects on the lanes (a
    // glm::vec2 per lane left this loop scalar: 7 M more instructions in the full-screen
    // plane's store-only frame)
    for (int i = 0; i < n; ++i) {
      b1[i] = (swapped ? f.q2[i] : f.q1[i]) * f.inv_sum[i];
      b2[i] = (swapped ? f.q1[i] : f.q2[i]) * f.inv_sum[i];
    }
    shading_.shade_run(first, triangle_->id, passed, count, b1, b2, f.depth);
  }

  // Books n edge-function values computed for `sample` (in edge_evaluations' units) to its
  // cost, when the cost counts them; the traversals call it beside their counter.
  bool counts_edges() const { return edge_cost_ != nullptr; }
  void count_edges(size_t sample, uint32_t n) {
    if (edge_cost_) edge_cost_[sample] += n;
  }

  // Stores what the shading policy still holds; the owner calls it after its last triangle.
  void flush() { shading_.flush(); }

  RasterCounters& counters() { return counters_; }

 private:
  static uint32_t* cost_of(const FrameTargets& targets, CostMeasure measure) {
    return targets.frame->cost.empty() || targets.cost_measure != measure
               ? nullptr
               : targets.frame->cost.data();
  }

  const FrameTargets& targets_;
  RasterCounters& counters_;
  uint32_t* depth_cost_;   // Frame::cost when it counts depth tests, else null
  uint32_t* shaded_cost_;  // ... shaded samples (forward; the deferred pass books its own)
  uint32_t* edge_cost_;    // ... edge-function evaluations
  const SetupTriangle* triangle_ = nullptr;
  const ClipBarycentrics* clipped_ = nullptr;
  UnsnappedWeights weights_{};
  bool weights_ready_ = false;  // weights_ are the current triangle's
  Shading shading_;
};

// The writer of the teaching variants (raster:full, bbox, scanline).
using TeachingWriter = FragmentWriter<ShadeEachFragment>;

}  // namespace rvr::raster

// SPDX-License-Identifier: Apache-2.0
// app/commands/render_repeated.h: the warm-up frames are rendered and left out of every
// figure; each timed frame's phases are kept in order behind the medians.
#include <gtest/gtest.h>

#include "app/commands/render_repeated.h"

namespace rvr {
namespace {

TEST(RenderRepeated, WarmUpFramesAreRenderedButNotTimed) {
  int calls = 0;
  // The n-th frame rendered takes n seconds of render and 10 n of build.
  const RenderResult r = render_repeated(3, 2, 0.5, 0, [&](Stats& stats, Frame&) {
    ++calls;
    stats.seconds[int(Phase::Render)] = calls;
    stats.seconds[int(Phase::Build)] = 10.0 * calls;
  });
  EXPECT_EQ(calls, 5);
  ASSERT_EQ(r.frame_seconds.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(r.frame_seconds[i][int(Phase::Render)], double(i + 3)) << "frames 3, 4 and 5";
    EXPECT_EQ(r.frame_seconds[i][int(Phase::Build)], 10.0 * double(i + 3));
  }
  EXPECT_EQ(r.median_seconds[int(Phase::Render)], 4.0);
  EXPECT_EQ(r.median_seconds[int(Phase::Load)], 0.5) << "loading, once";
  EXPECT_GE(r.timed_wall_seconds, 0.0);
}

TEST(RenderRepeated, NoWarmUpTimesEveryFrame) {
  int calls = 0;
  const RenderResult r = render_repeated(
      2, 0, 0.0, 0, [&](Stats& stats, Frame&) { stats.seconds[int(Phase::Render)] = ++calls; });
  EXPECT_EQ(calls, 2);
  ASSERT_EQ(r.frame_seconds.size(), 2u);
  EXPECT_EQ(r.frame_seconds[0][int(Phase::Render)], 1.0);
  EXPECT_EQ(r.median_seconds[int(Phase::Render)], 1.5);
}

}  // namespace
}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
// raster:tiled's lane helpers (raster/tiled/simd.h) against the scalar operations they stand
// for: the tiled rasterizer's bits are the teaching variants' only if every lane rounds as
// one value at a time does.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "raster/tiled/simd.h"

namespace rvr::raster::tiled {
namespace {

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Edge values span +-2^49 (raster/fixed_point.h). Beside random ones of every magnitude, the
// values where float's rounding is closest to a tie: k * 2^s plus half a float step (a tie,
// which rounds to the even neighbour: down for even k, up for odd k of 24 bits), and one more
// or less than that.
TEST(TiledSimd, ExactFloatLanesRoundAsTheScalarConversion) {
  std::vector<int64_t> values = {0, 1, -1, (int64_t(1) << 49) - 1, -(int64_t(1) << 49) + 1};
  const int64_t limit = int64_t(1) << 49;
  for (uint64_t k :
       {uint64_t(1), uint64_t(3), uint64_t(0x800001), uint64_t(0xFFFFFE), uint64_t(0xFFFFFF)}) {
    const int width = std::bit_width(k);
    for (int shift = 0; int64_t(k << shift) < limit; ++shift) {
      const int64_t base = int64_t(k << shift);
      values.insert(values.end(), {base + 1, -base - 1});
      if (width + shift <= 24) continue;  // every integer this size is a float
      const int64_t half = int64_t(1) << (width + shift - 25);
      for (int64_t v : {base + half, base + half + 1, base + half - 1, base - half})
        values.insert(values.end(), {v, -v});
    }
  }
  std::mt19937_64 rng(5);
  for (int i = 0; i < 20000; ++i) {
    const int bits = int(rng() % 50);
    const int64_t v = int64_t(rng() >> (64 - bits - 1)) >> 1;
    values.push_back(rng() & 1 ? v : -v);
  }
  // the values hold ties both ways (a double holds each exactly)
  size_t rounded_up = 0, rounded_down = 0;
  for (int64_t v : values) {
    rounded_up += double(float(v)) > double(v) && v > 0;
    rounded_down += double(float(v)) < double(v) && v > 0;
  }
  EXPECT_GT(rounded_up, 0u);
  EXPECT_GT(rounded_down, 0u);
  size_t wrong = 0;
  for (size_t first = 0; first < values.size(); first += kLanes) {
    I64x8 lanes = {};
    for (int l = 0; l < kLanes; ++l) lanes[l] = values[(first + size_t(l)) % values.size()];
    const F32x8 got = exact_float_lanes(lanes);
    for (int l = 0; l < kLanes; ++l)
      if (!same_bits(got[l], float(lanes[l])) && wrong++ < 5)
        ADD_FAILURE() << lanes[l] << " gave " << got[l] << ", not " << float(lanes[l]);
  }
  EXPECT_EQ(wrong, 0u) << "of " << values.size() << " values";
}

}  // namespace
}  // namespace rvr::raster::tiled

// SPDX-License-Identifier: Apache-2.0
#include "common/view/samples.h"

#include <array>
#include <cassert>

namespace rvr {

namespace {
// Direct3D's standard patterns, given there in 1/16 pixel about the centre; +8 moves them to
// the pixel's top-left corner.
constexpr std::array<glm::ivec2, 1> kPattern1{{{8, 8}}};
constexpr std::array<glm::ivec2, 4> kPattern4{{{6, 2}, {14, 6}, {2, 10}, {10, 14}}};
constexpr std::array<glm::ivec2, 16> kPattern16{{{9, 9},
                                                 {7, 5},
                                                 {5, 10},
                                                 {12, 7},
                                                 {3, 6},
                                                 {10, 13},
                                                 {13, 11},
                                                 {11, 3},
                                                 {6, 14},
                                                 {8, 1},
                                                 {4, 2},
                                                 {2, 12},
                                                 {0, 8},
                                                 {15, 4},
                                                 {14, 15},
                                                 {1, 0}}};
}  // namespace

bool is_supported_spp(int spp) { return spp == 1 || spp == 4 || spp == 16; }

std::span<const glm::ivec2> sample_pattern_sixteenths(int spp) {
  assert(is_supported_spp(spp));
  switch (spp) {
    case 4: return kPattern4;
    case 16: return kPattern16;
    default: return kPattern1;
  }
}

}  // namespace rvr

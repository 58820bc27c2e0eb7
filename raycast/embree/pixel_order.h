// SPDX-License-Identifier: Apache-2.0
#pragma once
// The shuffled pixel order of raycast:embree's mode=shuffled: every pixel of a width x height
// image once, in an order with no coherence between one pixel and the next, the same on every
// run and machine (a Fisher-Yates shuffle driven by std::mt19937_64, whose sequence the C++
// standard fixes, from one fixed seed).
#include <cstdint>
#include <vector>

namespace rvr::raycast {

// Pixel numbers y * width + x, each once, shuffled.
std::vector<uint32_t> shuffled_pixel_order(int width, int height);

}  // namespace rvr::raycast

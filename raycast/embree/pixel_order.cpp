// SPDX-License-Identifier: Apache-2.0
#include "raycast/embree/pixel_order.h"

#include <numeric>
#include <random>
#include <utility>

namespace rvr::raycast {

std::vector<uint32_t> shuffled_pixel_order(int width, int height) {
  std::vector<uint32_t> order(size_t(width) * size_t(height));
  std::iota(order.begin(), order.end(), 0u);
  // Not std::shuffle: its use of the engine is the library's choice, so the order could change
  // with the standard library. The modulo's bias is immaterial here.
  std::mt19937_64 engine(0x5eedc0e4e47ull);
  for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[engine() % i]);
  return order;
}

}  // namespace rvr::raycast

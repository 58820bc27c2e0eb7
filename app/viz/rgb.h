// SPDX-License-Identifier: Apache-2.0
#pragma once
// A display colour, 8-bit sRGB as it appears in the file, and the fixed colours the views'
// data are drawn in (whatever the theme).
#include <cstdint>

namespace rvr::viz {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};
inline constexpr Rgb kBlack{0, 0, 0};
inline constexpr Rgb kWhite{255, 255, 255};
inline constexpr Rgb kGrey{128, 128, 128};
inline constexpr Rgb kDarkGrey{48, 48, 48};
inline constexpr Rgb kPanel{24, 24, 28};  // the dark theme's background
inline constexpr Rgb kRed{230, 50, 40};
inline constexpr Rgb kYellow{250, 220, 40};
inline constexpr Rgb kCyan{40, 200, 230};

// `over` blended onto `under` by coverage 0 (under) to 255 (over), in sRGB.
Rgb blend(Rgb under, Rgb over, uint8_t coverage);

}  // namespace rvr::viz

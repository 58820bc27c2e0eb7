// SPDX-License-Identifier: Apache-2.0
#include "app/viz/theme.h"

#include "common/util/error.h"

namespace rvr::viz {

const Theme& dark_theme() {
  static const Theme theme{"dark",  kPanel, kDarkGrey, kWhite,   {150, 150, 160},
                           kYellow, kCyan,  kBlack,    kDarkGrey};
  return theme;
}

const Theme& light_theme() {
  // The emphasis and accent darkened from the dark theme's, to read on white paper.
  static const Theme theme{"light",       kWhite,          {225, 225, 230},
                           {20, 20, 24},  {100, 100, 110}, {160, 90, 0},
                           {0, 110, 150}, kWhite,          {205, 205, 210}};
  return theme;
}

const Theme& theme_named(std::string_view name) {
  if (name == "dark") return dark_theme();
  if (name == "light") return light_theme();
  throw_input_error("--theme must be dark or light, got '" + std::string(name) + "'");
}

}  // namespace rvr::viz

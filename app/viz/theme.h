// SPDX-License-Identifier: Apache-2.0
#pragma once
// The views' colours for everything that is not data: background, title band, text, and the
// black-or-white of "nothing here". Dark (the default) suits a projector in a dim hall; light
// suits print and slides with a white background. Data colours (the colour maps, the legends'
// swatches) are the same in both, so a legend means one thing whichever theme drew it.
#include <string>
#include <string_view>

#include "app/viz/rgb.h"

namespace rvr::viz {

struct Theme {
  std::string name;
  Rgb background;  // the canvas
  Rgb band;        // the title band
  Rgb text;        // titles and labels
  Rgb muted;       // secondary labels, frames, the unit of a colour bar
  Rgb emphasis;    // the subtitle's figures, a bar's value
  Rgb accent;      // section headings, the near plane
  Rgb empty;       // a diagram's or heat map's "nothing": no work, no triangle
  Rgb rule;        // grid lines between cells and pixels
};

const Theme& dark_theme();
const Theme& light_theme();
// "dark" or "light"; throws InputError naming anything else.
const Theme& theme_named(std::string_view name);

}  // namespace rvr::viz

// SPDX-License-Identifier: Apache-2.0
#pragma once
// What every view takes besides its own input: the theme, the enlargement of its images'
// pixels (--scale), and, for tests, a look at each picture before it is written.
#include <functional>
#include <string>

#include "app/viz/canvas.h"
#include "app/viz/theme.h"

namespace rvr::viz {

struct ViewStyle {
  const Theme* theme = &dark_theme();
  // Canvas pixels per image pixel, text drawn at the output's resolution; 0: the largest that
  // keeps the picture within kSlideWidth (app/viz/chart.h). Only views of images take it.
  int scale = 0;
  // Called with each picture before it is written (tests read its text boxes).
  std::function<void(const Canvas&)> inspect;

  // Calls inspect, then writes the picture to `path` (Canvas::write).
  void write(const Canvas& canvas, const std::string& path) const {
    if (inspect) inspect(canvas);
    canvas.write(path);
  }
};

}  // namespace rvr::viz

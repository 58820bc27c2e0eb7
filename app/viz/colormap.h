// SPDX-License-Identifier: Apache-2.0
#pragma once
// Viridis, the perceptually uniform colour map of Stéfan van der Walt and Nathaniel Smith
// (matplotlib 2.0's default, 2015): its published table (matplotlib's _cm_listed.py) sampled
// at every 32nd of its 256 entries and the last, interpolated linearly in sRGB between them.
// Dark purple at 0, yellow at 1; lightness rises monotonically, so a heat map reads the same
// in grey.
#include "app/viz/canvas.h"

namespace rvr::viz {

// t clamped to [0, 1]; NaN reads as 0.
Rgb viridis(float t);

}  // namespace rvr::viz

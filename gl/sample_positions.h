// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where llvmpipe puts the samples of a multisample framebuffer, and whether that is our
// pattern (common/view/samples.h). GL fixes the positions per driver; a count whose positions are
// not ours cannot be drawn with our sample contract, so the renderer refuses it.
//
// Orientation: this renderer draws with GL's window y pointing down our image (gl/programs.h
// negates clip y), so GL's window row 0 is our row 0 and a GL sample position (px, py) in
// [0, 1)^2 is our offset (px, py) from the pixel's top-left corner, in the same units.
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace rvr::gl {

// glGetMultisamplefv(GL_SAMPLE_POSITION) for every sample of a `samples`-sample framebuffer
// (GL may give more samples than asked: its count is the vector's size). Empty when GL cannot
// make one. Needs the context current (a ContextLock).
std::vector<glm::vec2> query_sample_positions(int samples);

// Empty when GL's positions for `spp` samples are ours, sample for sample in the same order;
// otherwise why not, for the renderer's InputError. spp 1 is GL's single-sample rule, the
// pixel centre, ours by definition. Needs the context current.
std::string sample_pattern_mismatch(int spp);

}  // namespace rvr::gl

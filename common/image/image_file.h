// SPDX-License-Identifier: Apache-2.0
#pragma once
// Images on disk through OpenImageIO. Colour is linear in memory; PNG gets sRGB 8-bit, EXR
// gets linear float. The format follows the file's extension (.png, .exr, and anything else
// OpenImageIO writes).
#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "common/util/output_file.h"

namespace rvr {

// Largest image side accepted, read or rendered; checked before any allocation.
inline constexpr int kMaxImageSide = 16384;

struct Image {
  int width = 0, height = 0;
  std::vector<glm::vec3> pixels;  // linear RGB, row 0 at the top
};

// Each writer goes through a temporary beside `path`, renamed onto it when whole
// (common/util/output_file.h), and throws InputError naming `path` on failure.
void write_image(const std::string& path, const Image& image);
// The same into one output of a batch: the temporary is written and closed, and the batch
// renames it with the others.
void write_image(OutputFile& file, const Image& image);

// A width x height image whose rows come from row(y, pixels) one at a time, in order (width
// linear RGB values a row): for images too large to hold twice, such as a frame's.
using ImageRowSource = std::function<void(int y, glm::vec3* pixels)>;
void write_rows(OutputFile& file, int width, int height, const ImageRowSource& row);

// Refuses, before rendering, a path whose extension no OpenImageIO writer takes; throws
// InputError naming it.
void check_image_format(const std::string& path);

// Linear RGB; `subimage`: the image of that index in a file of several (an animation's frame).
Image read_image(const std::string& path, int subimage = 0);
int subimage_count(const std::string& path);  // images the file holds: an animation's frames

uint8_t linear_to_srgb8(float linear);
float srgb8_to_linear(uint8_t srgb);
float srgb_to_linear(float encoded);  // encoded in [0, 1]

}  // namespace rvr

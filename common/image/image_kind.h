// SPDX-License-Identifier: Apache-2.0
#pragma once
// What an image file holds, in words, for an error that names what a file is beside what was
// expected: "3 uint8 channels (R, G, B) in a PNG".
#include <OpenImageIO/imageio.h>

#include <string>

namespace rvr {

std::string image_kind(const OIIO::ImageInput& in);

// Whether every channel is floating point (half, float or double): view depths, linear colour.
bool has_float_channels(const OIIO::ImageSpec& spec);
// Whether every channel is a 32-bit unsigned integer: triangle ids.
bool has_uint32_channels(const OIIO::ImageSpec& spec);
// Whether any channel is a 32- or 64-bit integer, which no colour file holds (8- and 16-bit
// are colour): ids, or other data.
bool has_wide_integer_channel(const OIIO::ImageSpec& spec);

}  // namespace rvr

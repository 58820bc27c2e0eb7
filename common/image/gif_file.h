// SPDX-License-Identifier: Apache-2.0
#pragma once
// Animations as GIF (GIF89a, CompuServe 1990): one global palette of 256 colours for every
// frame, each frame LZW-coded whole, each with its own delay, looping forever.
//
// The palette keeps chosen colours exactly: a picture's legend colours come out of the file
// with the very bytes they went in with, and no other colour is mapped onto them, so a
// decoder can count a legend colour's pixels and get the frame's count. The rest of the
// palette is filled with the frames' other colours, all of them where they fit, else by
// median cut (Heckbert, "Color image quantization for frame buffer display", SIGGRAPH 1982)
// weighted by how many pixels hold each colour.
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <unordered_map>
#include <vector>

#include "common/image/image_file.h"

namespace rvr {

inline constexpr int kGifPaletteSize = 256;

// An 8-bit sRGB colour packed as 0xRRGGBB.
using PackedRgb = uint32_t;
inline PackedRgb pack_rgb(glm::u8vec3 c) {
  return PackedRgb(c.x) << 16 | PackedRgb(c.y) << 8 | c.z;
}

struct GifPalette {
  std::vector<PackedRgb> colors;                    // at most kGifPaletteSize
  std::unordered_map<PackedRgb, uint8_t> index_of;  // every colour of the frames
};

// The palette for frames of packed colours: the kept colours first (at most
// kGifPaletteSize, duplicates once), then the others. Every colour of the frames has an
// index; a kept colour's is its own entry, any other's an entry that is no kept colour.
GifPalette make_gif_palette(std::span<const std::vector<PackedRgb>> frames,
                            std::span<const glm::u8vec3> kept);

// Frames of one size (linear RGB, each written as 8-bit sRGB) into `file`, frame i shown for
// delays_centiseconds[i] (1 to 65535); throws InputError naming the file when the frames or
// delays do not fit. Closes the file; the caller (or its batch) commits it.
void write_gif(OutputFile& file, const std::vector<Image>& frames,
               std::span<const int> delays_centiseconds, std::span<const glm::u8vec3> kept);

}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
#pragma once
// A frame as pictures and files: its resolved colour, its depth and ids as pictures, and its
// raw per-sample buffers as EXR, through common/image/image_file.h.
#include <cstdint>
#include <string>
#include <vector>

#include "common/frame/frame.h"
#include "common/image/image_file.h"

namespace rvr {

Image resolve_color(const Frame& frame);
// Sample 0 of each pixel: the depth as grey (near white), the id as a hashed colour.
Image depth_image(const Frame& frame);
Image id_image(const Frame& frame);

// write_image(path, resolve_color(frame)), the same file, resolved and written a row at a
// time: no image-sized copy beside the frame (for the largest frames, and streaming's bound).
void write_frame_color(const std::string& path, const Frame& frame);
// The raw per-sample buffers as EXR, one channel per sample, in the order of
// sample_pattern_sixteenths (common/view/samples.h): at 1 spp one channel, "Z" or "id"; at N
// spp channels "Z0" .. "Z{N-1}" or "id0" .. "id{N-1}". Depth is the view depth as float (+inf
// where nothing was hit); ids are 32-bit unsigned (kNoTriangle, 4294967295, where nothing
// was hit). `rvr compare --depth-image/--id-image` reads the same encodings.
void write_depth_exr(const std::string& path, const Frame& frame);
void write_id_exr(const std::string& path, const Frame& frame);
// The same into one output of a batch (write_image's OutputFile form).
void write_frame_color(OutputFile& file, const Frame& frame);
void write_depth_exr(OutputFile& file, const Frame& frame);
void write_id_exr(OutputFile& file, const Frame& frame);

// The per-sample buffers back from an EXR as write_depth_exr / write_id_exr write them,
// sample-major per pixel like Frame (index (y * width + x) * spp + s). Throws InputError
// naming the file when it cannot be read, is not width x height, has not exactly spp
// channels, or (ids) its channels are not 32-bit unsigned integers.
std::vector<float> read_depth_exr(const std::string& path, int width, int height, int spp);
std::vector<uint32_t> read_id_exr(const std::string& path, int width, int height, int spp);

}  // namespace rvr

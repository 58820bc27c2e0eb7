#pragma once
// Images on disk through OpenImageIO. Colour is linear in memory; PNG gets sRGB 8-bit, EXR
// gets linear float. The format follows the file's extension (.png, .exr, and anything else
// OpenImageIO writes).
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "common/frame.h"
#include "common/output_file.h"

namespace rvr {

struct Image {
  int width = 0, height = 0;
  std::vector<glm::vec3> pixels;  // linear RGB, row 0 at the top
};

Image resolve_color(const Frame& frame);
// Sample 0 of each pixel: the depth as grey (near white), the id as a hashed colour.
Image depth_image(const Frame& frame);
Image id_image(const Frame& frame);

// Each writer goes through a temporary beside `path`, renamed onto it when whole
// (common/output_file.h), and throws InputError naming `path` on failure.
void write_image(const std::string& path, const Image& image);
// write_image(path, resolve_color(frame)), the same file, resolved and written a row at a
// time: no image-sized copy beside the frame (for the largest frames, and streaming's bound).
void write_frame_color(const std::string& path, const Frame& frame);
// The raw per-sample buffers as EXR, one channel per sample, in the order of
// sample_pattern_sixteenths (common/samples.h): at 1 spp one channel, "Z" or "id"; at N spp
// channels "Z0" .. "Z{N-1}" or "id0" .. "id{N-1}". Depth is the view depth as float (+inf
// where nothing was hit); ids are 32-bit unsigned (kNoTriangle, 4294967295, where nothing
// was hit). `rvr compare --depth-image/--id-image` reads the same encodings.
void write_depth_exr(const std::string& path, const Frame& frame);
void write_id_exr(const std::string& path, const Frame& frame);
// The same into one output of a batch: the temporary is written and closed, and the batch
// renames it with the others.
void write_image(OutputFile& file, const Image& image);
void write_frame_color(OutputFile& file, const Frame& frame);
void write_depth_exr(OutputFile& file, const Frame& frame);
void write_id_exr(OutputFile& file, const Frame& frame);
// Frames of one size as an animation (a GIF: one subimage per frame, looping forever, at
// `frames_per_second`), through OpenImageIO's multi-subimage output; throws InputError when
// the format cannot hold several images.
void write_animation(OutputFile& file, const std::vector<Image>& frames, int frames_per_second);
// Refuses, before rendering, a path whose extension no OpenImageIO writer takes; throws
// InputError naming it.
void check_image_format(const std::string& path);

Image read_image(const std::string& path);    // linear RGB
int subimage_count(const std::string& path);  // images the file holds: an animation's frames

// The per-sample buffers back from an EXR as write_depth_exr / write_id_exr write them,
// sample-major per pixel like Frame (index (y * width + x) * spp + s). Throws InputError
// naming the file when it cannot be read, is not width x height, has not exactly spp
// channels, or (ids) its channels are not 32-bit unsigned integers.
std::vector<float> read_depth_exr(const std::string& path, int width, int height, int spp);
std::vector<uint32_t> read_id_exr(const std::string& path, int width, int height, int spp);

uint8_t linear_to_srgb8(float linear);
float srgb8_to_linear(uint8_t srgb);
float srgb_to_linear(float encoded);  // encoded in [0, 1]

}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
#include "common/frame/frame_files.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/image/image_kind.h"
#include "common/image/oiio_output.h"
#include "common/shading/shading.h"
#include "common/util/error.h"

namespace rvr {

Image resolve_color(const Frame& frame) {
  return Image{frame.width, frame.height, frame.resolve()};
}

Image depth_image(const Frame& frame) {
  // Grey from the nearest to the farthest depth found in the frame; misses stay black.
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (size_t p = 0; p < size_t(frame.width) * frame.height; ++p) {
    const float d = frame.depth[p * frame.spp];
    if (std::isfinite(d)) {
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
  }
  Image image{frame.width, frame.height, {}};
  image.pixels.resize(size_t(frame.width) * frame.height);
  for (size_t p = 0; p < image.pixels.size(); ++p) {
    const float d = frame.depth[p * frame.spp];
    const float g = !std::isfinite(d) ? 0.0f : hi > lo ? 1.0f - 0.9f * (d - lo) / (hi - lo) : 1.0f;
    image.pixels[p] = glm::vec3(g * g);  // squared: grey steps look even once sRGB-encoded
  }
  return image;
}

Image id_image(const Frame& frame) {
  Image image{frame.width, frame.height, {}};
  image.pixels.resize(size_t(frame.width) * frame.height);
  for (size_t p = 0; p < image.pixels.size(); ++p) {
    const uint32_t id = frame.triangle[p * frame.spp];
    image.pixels[p] = id == kNoTriangle ? glm::vec3(0.0f) : id_color(id);
  }
  return image;
}

void write_frame_color(OutputFile& file, const Frame& frame) {
  write_rows(file, frame.width, frame.height,
             [&](int y, glm::vec3* pixels) { frame.resolve_row(y, pixels); });
}

namespace {

// Names of the per-sample channels: "Z" at 1 spp, "Z0", "Z1", ... above.
std::vector<std::string> sample_channel_names(const std::string& base, int spp) {
  if (spp == 1) return {base};
  std::vector<std::string> names;
  for (int s = 0; s < spp; ++s) names.push_back(base + std::to_string(s));
  return names;
}

// One channel per sample, the frame's buffer as it is (it is sample-major per pixel already).
template <class T>
void write_sample_exr(OutputFile& file, const Frame& frame, const FrameBuffer<T>& samples,
                      const OIIO::TypeDesc& type, const std::string& base) {
  OIIO::ImageSpec spec(frame.width, frame.height, frame.spp, type);
  spec.channelnames = sample_channel_names(base, frame.spp);
  write_through_oiio(file, spec,
                     [&](OIIO::ImageOutput& out) { return out.write_image(type, samples.data()); });
}

// The buffer of a file write_sample_exr wrote, checked against the kind, size and count
// expected: `what` names it, `expected` says what it must hold.
template <class T>
std::vector<T> read_sample_exr(const std::string& path, int width, int height, int spp,
                               OIIO::TypeDesc type, const char* what, const char* expected) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw_input_error(path, 0, std::string("cannot read ") + what + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  const bool right_kind =
      type == OIIO::TypeDesc::UINT32 ? has_uint32_channels(spec) : has_float_channels(spec);
  if (!right_kind)
    throw_input_error(path, 0,
                      std::string(what) + " holds " + image_kind(*in) + "; expected " + expected);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (spec.width != width || spec.height != height)
    throw_input_error(path, 0,
                      std::string(what) + " is " + std::to_string(spec.width) + "x" +
                          std::to_string(spec.height) + ", the comparison renders " + size);
  if (spec.nchannels != spp)
    throw_input_error(path, 0,
                      std::string(what) + " holds " + image_kind(*in) + "; at " +
                          std::to_string(spp) + " spp it needs one channel per sample, " +
                          std::to_string(spp) + " (rvr info --json lists the sample positions)");
  std::vector<T> samples(size_t(width) * height * spp);
  if (!in->read_image(0, 0, 0, spp, type, samples.data()))
    throw_input_error(path, 0, std::string("cannot read ") + what + ": " + in->geterror());
  in->close();
  return samples;
}

}  // namespace

void write_depth_exr(OutputFile& file, const Frame& frame) {
  write_sample_exr(file, frame, frame.depth, OIIO::TypeDesc::FLOAT, "Z");
}

void write_id_exr(OutputFile& file, const Frame& frame) {
  write_sample_exr(file, frame, frame.triangle, OIIO::TypeDesc::UINT32, "id");
}

std::vector<float> read_depth_exr(const std::string& path, int width, int height, int spp) {
  return read_sample_exr<float>(path, width, height, spp, OIIO::TypeDesc::FLOAT, "depth image",
                                "an EXR of float view depths, one channel per sample (rvr render "
                                "--depth-out x.exr writes one)");
}

std::vector<uint32_t> read_id_exr(const std::string& path, int width, int height, int spp) {
  return read_sample_exr<uint32_t>(path, width, height, spp, OIIO::TypeDesc::UINT32, "id image",
                                   "an EXR of 32-bit unsigned triangle ids (uint), one channel "
                                   "per sample (rvr render --id-out x.exr writes one)");
}

void write_frame_color(const std::string& path, const Frame& frame) {
  write_committed(path, [&](OutputFile& file) { write_frame_color(file, frame); });
}

void write_depth_exr(const std::string& path, const Frame& frame) {
  write_committed(path, [&](OutputFile& file) { write_depth_exr(file, frame); });
}

void write_id_exr(const std::string& path, const Frame& frame) {
  write_committed(path, [&](OutputFile& file) { write_id_exr(file, frame); });
}

}  // namespace rvr

// SPDX-License-Identifier: Apache-2.0
#include "common/image/image_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/image/image_kind.h"
#include "common/image/oiio_output.h"
#include "common/util/error.h"
#include "common/util/stderr_capture.h"

namespace rvr {

uint8_t linear_to_srgb8(float linear) {
  if (!(linear > 0.0f)) return 0;  // also catches NaN
  if (linear >= 1.0f) return 255;
  const float srgb =
      linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
  return uint8_t(std::lround(srgb * 255.0f));
}

float srgb_to_linear(float s) {
  return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
}

float srgb8_to_linear(uint8_t value) { return srgb_to_linear(float(value) / 255.0f); }

namespace {
bool is_float_format(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext == ".exr" || ext == ".hdr" || ext == ".tif" || ext == ".tiff" || ext == ".pfm";
}
}  // namespace

void write_rows(OutputFile& file, int width, int height, const ImageRowSource& row) {
  const bool linear = is_float_format(file.target());
  OIIO::ImageSpec spec(width, height, 3, linear ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", linear ? "Linear" : "sRGB");
  write_through_oiio(file, spec, [&](OIIO::ImageOutput& out) {
    std::vector<glm::vec3> pixels(static_cast<size_t>(width));
    std::vector<uint8_t> bytes(linear ? 0 : size_t(width) * 3);
    for (int y = 0; y < height; ++y) {
      row(y, pixels.data());
      if (linear) {
        if (!out.write_scanline(y, 0, OIIO::TypeDesc::FLOAT, pixels.data())) return false;
        continue;
      }
      for (size_t x = 0; x < pixels.size(); ++x)
        for (int c = 0; c < 3; ++c) bytes[x * 3 + c] = linear_to_srgb8(pixels[x][c]);
      if (!out.write_scanline(y, 0, OIIO::TypeDesc::UINT8, bytes.data())) return false;
    }
    return true;
  });
}

void check_image_format(const std::string& path) {
  if (OIIO::ImageOutput::create(path)) return;
  OIIO::geterror();  // read, so that it is not reported with a later error
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension.empty())
    throw_input_error(path, 0, "has no extension to tell the image format (.png, .exr, ...)");
  throw_input_error(path, 0,
                    "no image format that OpenImageIO writes has the extension " + extension +
                        " (.png, .exr, ...)");
}

void write_image(OutputFile& file, const Image& image) {
  write_rows(file, image.width, image.height, [&](int y, glm::vec3* pixels) {
    std::copy_n(image.pixels.begin() + std::ptrdiff_t(y) * image.width, image.width, pixels);
  });
}

void write_image(const std::string& path, const Image& image) {
  write_committed(path, [&](OutputFile& file) { write_image(file, image); });
}

int subimage_count(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw_input_error(path, 0, "cannot read image: " + OIIO::geterror());
  int n = 1;
  OIIO::ImageSpec spec;
  while (in->seek_subimage(n, 0, spec)) ++n;
  return n;
}

namespace {
// OpenImageIO's errors can run to several lines (libpng's, then its own); ours is one.
std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }
}  // namespace

Image read_image(const std::string& path, int subimage) {
  const StderrCapture quiet;  // libpng prints its own line on a corrupt file; the error says it
  // Colour as the file stores it: OpenImageIO would multiply it by alpha (associate it), which
  // turns a texel or pixel of alpha 0 black. rvr draws no transparency, so alpha is ignored.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) throw_input_error(path, 0, "cannot read image: " + first_line(OIIO::geterror()));
  if (subimage != 0 && !in->seek_subimage(subimage, 0))
    throw_input_error(path, 0, "has no image " + std::to_string(subimage));
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 1 || spec.height < 1 || spec.width > kMaxImageSide ||
      spec.height > kMaxImageSide)
    throw_input_error(path, 0,
                      "image size " + std::to_string(spec.width) + "x" +
                          std::to_string(spec.height) + " is out of range");
  if (has_wide_integer_channel(spec))
    throw_input_error(path, 0,
                      "holds " + image_kind(*in) +
                          ": triangle ids or other data, not colour; expected a colour image "
                          "(8- or 16-bit sRGB, or float linear)");
  const int channels = spec.nchannels;
  std::vector<float> data(size_t(spec.width) * spec.height * channels);
  if (!in->read_image(subimage, 0, 0, channels, OIIO::TypeDesc::FLOAT, data.data()))
    throw_input_error(path, 0, "cannot read image: " + first_line(in->geterror()));
  // 8- and 16-bit files are sRGB-encoded; float files are linear.
  const bool encoded = !spec.format.is_floating_point();
  Image image{spec.width, spec.height, {}};
  image.pixels.resize(size_t(spec.width) * spec.height);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    glm::vec3 rgb;
    // grey (+ alpha) files: the grey channel three times; alpha is not colour
    for (int c = 0; c < 3; ++c) rgb[c] = data[i * channels + (channels < 3 ? 0 : c)];
    if (encoded)
      for (int c = 0; c < 3; ++c) rgb[c] = srgb_to_linear(rgb[c]);
    image.pixels[i] = rgb;
  }
  in->close();
  return image;
}

}  // namespace rvr

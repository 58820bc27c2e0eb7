#include "common/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <limits>

#include "common/error.h"
#include "common/output_file.h"
#include "common/shading.h"
#include "common/stderr_capture.h"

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

namespace {
bool is_float_format(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext == ".exr" || ext == ".hdr" || ext == ".tif" || ext == ".tiff" || ext == ".pfm";
}
}  // namespace

namespace {

// OpenImageIO writes through the output's own stream, so that every short write is seen with
// its errno: writing by name, OpenImageIO let a full disk pass (a truncated file, no error).
class CheckedProxy final : public OIIO::Filesystem::IOFile {
 public:
  explicit CheckedProxy(OutputFile& file) : IOFile(file.stream(), Write), file_(file) {}
  size_t write(const void* buffer, size_t size) override {
    return checked(IOFile::write(buffer, size), size);
  }
  size_t pwrite(const void* buffer, size_t size, int64_t offset) override {
    return checked(IOFile::pwrite(buffer, size, offset), size);
  }

 private:
  size_t checked(size_t written, size_t size) {
    if (written != size) file_.note_error(errno);
    return written;
  }
  OutputFile& file_;
};

// Writes `file`'s temporary in the format of its target's extension: write(out) after open,
// then every error of OpenImageIO and of the stream is checked, and the temporary closed.
template <class Write>
void write_through_oiio(OutputFile& file, const OIIO::ImageSpec& spec, Write&& write) {
  CheckedProxy proxy(file);  // outlives `out`, which may touch it until destroyed
  auto out = OIIO::ImageOutput::create(file.target());
  if (!out) file.fail("cannot write this image format: " + OIIO::geterror());
  // A format that cannot take a proxy writes the temporary by name (same file, same checks
  // of OpenImageIO's own).
  if (out->supports("ioproxy")) out->set_ioproxy(&proxy);
  bool ok = out->open(file.temporary(), spec) && write(*out);
  ok = out->close() && ok;
  if (!ok || out->has_error()) {
    const std::string reason = out->geterror();
    file.close();  // a short write it saw throws here, with the system's reason
    file.fail("cannot write image: " + reason);
  }
  file.close();
}

// Writes a width x height image whose rows come from row(y, pixels) one at a time, in order
// (linear RGB; PNG and the other 8-bit formats get sRGB).
template <class Row>
void write_rows(OutputFile& file, int width, int height, Row&& row) {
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

// The one-output form of each writer: its own temporary, renamed when whole.
template <class Write>
void write_committed(const std::string& path, Write&& write) {
  OutputFile file(path);
  write(file);
  file.commit();
}

}  // namespace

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

void write_animation(OutputFile& file, const std::vector<Image>& frames, int frames_per_second) {
  if (frames.empty()) file.fail("an animation needs at least one frame");
  CheckedProxy proxy(file);  // outlives `out`, as in write_through_oiio
  auto out = OIIO::ImageOutput::create(file.target());
  if (!out) file.fail("cannot write this image format: " + OIIO::geterror());
  if (frames.size() > 1 && !out->supports("multiimage"))
    file.fail("this image format holds one image, not an animation (use .gif)");
  if (out->supports("ioproxy")) out->set_ioproxy(&proxy);
  std::vector<OIIO::ImageSpec> specs;
  for (const Image& frame : frames) {
    OIIO::ImageSpec spec(frame.width, frame.height, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    spec.attribute("oiio:Movie", 1);
    spec.attribute("oiio:LoopCount", 0);  // forever
    const int rate[2] = {frames_per_second, 1};
    spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
    specs.push_back(spec);
  }
  bool ok = out->open(file.temporary(), int(specs.size()), specs.data());
  std::vector<uint8_t> bytes;
  for (size_t i = 0; ok && i < frames.size(); ++i) {
    if (i > 0) ok = out->open(file.temporary(), specs[i], OIIO::ImageOutput::AppendSubimage);
    bytes.resize(frames[i].pixels.size() * 3);
    for (size_t p = 0; p < frames[i].pixels.size(); ++p)
      for (int c = 0; c < 3; ++c) bytes[p * 3 + c] = linear_to_srgb8(frames[i].pixels[p][c]);
    ok = ok && out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
  }
  ok = out->close() && ok;
  if (!ok || out->has_error()) {
    const std::string reason = out->geterror();
    file.close();
    file.fail("cannot write animation: " + reason);
  }
  file.close();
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
                      OIIO::TypeDesc type, const std::string& base) {
  OIIO::ImageSpec spec(frame.width, frame.height, frame.spp, type);
  spec.channelnames = sample_channel_names(base, frame.spp);
  write_through_oiio(file, spec,
                     [&](OIIO::ImageOutput& out) { return out.write_image(type, samples.data()); });
}

// The buffer of a file write_sample_exr wrote, checked against the size and count expected.
template <class T>
std::vector<T> read_sample_exr(const std::string& path, int width, int height, int spp,
                               OIIO::TypeDesc type, const char* what) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw_input_error(path, 0, std::string("cannot read ") + what + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (spec.width != width || spec.height != height)
    throw_input_error(path, 0,
                      std::string(what) + " is " + std::to_string(spec.width) + "x" +
                          std::to_string(spec.height) + ", the comparison renders " + size);
  if (spec.nchannels != spp)
    throw_input_error(path, 0,
                      std::string(what) + " has " + std::to_string(spec.nchannels) +
                          " channels; at " + std::to_string(spp) +
                          " spp it needs one per sample, " + std::to_string(spp) +
                          " (rvr info --json lists the sample positions)");
  if (type == OIIO::TypeDesc::UINT32)
    for (int c = 0; c < spec.nchannels; ++c)
      if (spec.channelformat(c) != OIIO::TypeDesc::UINT32)
        throw_input_error(path, 0,
                          std::string(what) + " channel " + std::string(spec.channel_name(c)) +
                              " is " + spec.channelformat(c).c_str() +
                              ", not a 32-bit unsigned integer (uint)");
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
  return read_sample_exr<float>(path, width, height, spp, OIIO::TypeDesc::FLOAT, "depth image");
}

std::vector<uint32_t> read_id_exr(const std::string& path, int width, int height, int spp) {
  return read_sample_exr<uint32_t>(path, width, height, spp, OIIO::TypeDesc::UINT32, "id image");
}

void write_image(const std::string& path, const Image& image) {
  write_committed(path, [&](OutputFile& file) { write_image(file, image); });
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

Image read_image(const std::string& path) {
  const StderrCapture quiet;  // libpng prints its own line on a corrupt file; the error says it
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw_input_error(path, 0, "cannot read image: " + first_line(OIIO::geterror()));
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width < 1 || spec.height < 1 || spec.width > kMaxImageSide ||
      spec.height > kMaxImageSide)
    throw_input_error(path, 0,
                      "image size " + std::to_string(spec.width) + "x" +
                          std::to_string(spec.height) + " is out of range");
  const int channels = spec.nchannels;
  std::vector<float> data(size_t(spec.width) * spec.height * channels);
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, data.data()))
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

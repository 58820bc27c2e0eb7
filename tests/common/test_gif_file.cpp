// SPDX-License-Identifier: Apache-2.0
// GIF writing (common/image/gif_file.h): the kept colours survive exactly, and a decoder
// (OpenImageIO, through giflib) reads back every frame, its pixels and its delay.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/image/gif_file.h"
#include "common/util/error.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

constexpr glm::u8vec3 kRed{230, 50, 40}, kYellow{250, 220, 40};

glm::vec3 linear(glm::u8vec3 c) {
  return {srgb8_to_linear(c.x), srgb8_to_linear(c.y), srgb8_to_linear(c.z)};
}

// A frame of thousands of colours (a seeded noise around red, so that a quantiser would
// merge red into its neighbours), with red at every pixel where (x + y + f) % 7 == 0.
Image busy_frame(int w, int h, int f, uint64_t& reds) {
  std::mt19937 rng(uint32_t(17 + f));
  std::uniform_int_distribution<int> near(-12, 12);
  Image image{w, h, {}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      glm::u8vec3 c(uint8_t(230 + near(rng) / 2), uint8_t(50 + near(rng)), uint8_t(40 + near(rng)));
      if (c == kRed) c.z += 1;  // noise that happens to be red is not red
      if ((x + y + f) % 7 == 0) {
        c = kRed;
        ++reds;
      }
      image.pixels.push_back(linear(c));
    }
  return image;
}

struct Decoded {
  std::vector<std::vector<glm::u8vec3>> frames;
  std::vector<int> delays;  // centiseconds, as OpenImageIO reports them
};
Decoded decode(const std::string& path) {
  Decoded d;
  auto in = OIIO::ImageInput::open(path);
  EXPECT_TRUE(in) << OIIO::geterror();
  if (!in) return d;
  for (int s = 0; in->seek_subimage(s, 0); ++s) {
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<uint8_t> bytes(size_t(spec.width) * spec.height * spec.nchannels);
    EXPECT_TRUE(in->read_image(s, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, bytes.data()));
    std::vector<glm::u8vec3> pixels;
    for (size_t i = 0; i < bytes.size(); i += size_t(spec.nchannels))
      pixels.push_back({bytes[i], bytes[i + 1], bytes[i + 2]});
    d.frames.push_back(std::move(pixels));
    // frames a second, as a rational or (older OpenImageIO) a float
    const OIIO::ParamValue* rate = spec.find_attribute("FramesPerSecond");
    double fps = 0;
    if (rate && rate->type() == OIIO::TypeRational) {
      const int* r = static_cast<const int*>(rate->data());
      fps = r[1] ? double(r[0]) / double(r[1]) : 0.0;
    } else if (rate) {
      fps = rate->get_float();
    }
    d.delays.push_back(fps > 0 ? int(std::lround(100.0 / fps)) : -1);
  }
  return d;
}

TEST(GifFile, KeptColoursSurviveExactlyAmongThousandsOfOthers) {
  testing::TempFolder dir;
  const std::string path = dir.path("a.gif");
  std::vector<Image> frames;
  std::vector<uint64_t> reds(3, 0);
  for (int f = 0; f < 3; ++f) frames.push_back(busy_frame(64, 48, f, reds[size_t(f)]));
  const std::vector<int> delays = {100, 100, 500};
  const std::vector<glm::u8vec3> kept = {kRed, kYellow};
  {
    OutputFile file(path);
    write_gif(file, frames, delays, kept);
    file.commit();
  }
  const Decoded d = decode(path);
  ASSERT_EQ(d.frames.size(), 3u);
  for (int f = 0; f < 3; ++f) {
    const auto& pixels = d.frames[size_t(f)];
    ASSERT_EQ(pixels.size(), 64u * 48u);
    EXPECT_EQ(uint64_t(std::count(pixels.begin(), pixels.end(), kRed)), reds[size_t(f)])
        << "frame " << f << ": every red pixel red, and nothing else";
    EXPECT_GT(reds[size_t(f)], 400u);
    // the others quantised, but close: median cut over a small cube of colours
    for (size_t i = 0; i < pixels.size(); ++i) {
      const glm::vec3 in = frames[size_t(f)].pixels[i];
      const glm::u8vec3 want(linear_to_srgb8(in.x), linear_to_srgb8(in.y), linear_to_srgb8(in.z));
      const glm::ivec3 error = glm::abs(glm::ivec3(pixels[i]) - glm::ivec3(want));
      ASSERT_LE(std::max({error.x, error.y, error.z}), 8) << "frame " << f << " pixel " << i;
    }
  }
  EXPECT_EQ(d.delays, delays) << "each frame's own delay, the last held";
}

TEST(GifFile, APaletteOfFewColoursHoldsEachExactly) {
  const std::vector<PackedRgb> frame = {0x102030, 0x102031, 0xFFFFFF, 0x102030, 0xE63228};
  const std::vector<std::vector<PackedRgb>> frames = {frame};
  const std::vector<glm::u8vec3> kept = {kRed, kRed};
  const GifPalette p = make_gif_palette(frames, kept);
  ASSERT_EQ(p.colors.size(), 4u) << "red once, then the three others";
  EXPECT_EQ(p.colors[0], pack_rgb(kRed));
  for (const PackedRgb c : frame) EXPECT_EQ(p.colors[p.index_of.at(c)], c);
}

TEST(GifFile, NoOtherColourIsMappedOntoAKeptOne) {
  // 4096 colours, red among them: the median cut's boxes around red average to colours of
  // their own, never to red's entry
  std::vector<PackedRgb> frame;
  for (int r = 200; r < 256; r += 2)
    for (int g = 30; g < 70; g += 2)
      for (int b = 20; b < 60; b += 4)
        frame.push_back(PackedRgb(r) << 16 | PackedRgb(g) << 8 | PackedRgb(b));
  const std::vector<std::vector<PackedRgb>> frames = {frame};
  const std::vector<glm::u8vec3> kept = {kRed};
  const GifPalette p = make_gif_palette(frames, kept);
  EXPECT_EQ(p.colors.size(), size_t(kGifPaletteSize));
  for (const PackedRgb c : frame) {
    const uint8_t i = p.index_of.at(c);
    EXPECT_EQ(c == pack_rgb(kRed), i == 0) << std::hex << c;
    if (c != pack_rgb(kRed)) {
      EXPECT_NE(p.colors[i], pack_rgb(kRed)) << std::hex << c;
    }
  }
}

TEST(GifFile, RefusesFramesOfTwoSizesAndBadDelays) {
  testing::TempFolder dir;
  const Image a{2, 2, std::vector<glm::vec3>(4)}, b{3, 2, std::vector<glm::vec3>(6)};
  const std::vector<Image> two_sizes = {a, b}, one = {a};
  const std::vector<int> two = {10, 10}, zero = {0};
  {
    OutputFile file(dir.path("x.gif"));
    EXPECT_THROW(write_gif(file, two_sizes, two, {}), InputError);
  }
  {
    OutputFile file(dir.path("y.gif"));
    EXPECT_THROW(write_gif(file, one, zero, {}), InputError);
  }
  EXPECT_TRUE(dir.files().empty());
}

}  // namespace
}  // namespace rvr

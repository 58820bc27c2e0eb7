// SPDX-License-Identifier: Apache-2.0
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "common/frame/frame_files.h"
#include "common/shading/shading.h"
#include "tests/common/expect_error.h"
#include "tests/common/small_filesystem.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

using testing::read_file;
using testing::TempFolder;

Image gradient(int w, int h) {
  Image image{w, h, {}};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      image.pixels.push_back({float(x) / float(w - 1), float(y) / float(h - 1), 0.25f});
  return image;
}

TEST(ImageIo, SrgbEncodingRoundTripsEveryByte) {
  for (int v = 0; v < 256; ++v) EXPECT_EQ(linear_to_srgb8(srgb8_to_linear(uint8_t(v))), v);
  EXPECT_EQ(linear_to_srgb8(-1.0f), 0);
  EXPECT_EQ(linear_to_srgb8(2.0f), 255);
  EXPECT_EQ(linear_to_srgb8(std::nanf("")), 0);
  EXPECT_EQ(linear_to_srgb8(0.5f), 188);  // the sRGB curve, not a plain gamma
}

TEST(ImageIo, PngWritesSrgbAndReadsBackToTheSameBytes) {
  TempFolder dir;
  const Image image = gradient(17, 9);
  write_image(dir.path("g.png"), image);
  const Image back = read_image(dir.path("g.png"));
  ASSERT_EQ(back.width, 17);
  ASSERT_EQ(back.height, 9);
  for (size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(linear_to_srgb8(back.pixels[i][c]), linear_to_srgb8(image.pixels[i][c]));
  // Row 0 is the top of the file.
  EXPECT_EQ(linear_to_srgb8(back.pixels[0].y), 0);
}

// An RGBA file written with OpenImageIO itself: colour `rgb` (8-bit sRGB values, or linear
// floats for EXR) at every pixel, with the alpha of each column from `alphas`.
void write_rgba(const std::string& path, const float rgb[3], const std::vector<float>& alphas,
                bool floats) {
  const int w = int(alphas.size());
  OIIO::ImageSpec spec(w, 1, 4, floats ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  spec.alpha_channel = 3;
  spec.attribute("oiio:UnassociatedAlpha", 1);  // the colour is written as given
  std::vector<float> data;
  for (float a : alphas) data.insert(data.end(), {rgb[0], rgb[1], rgb[2], a});
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out && out->open(path, spec)) << OIIO::geterror();
  out->write_image(OIIO::TypeDesc::FLOAT, data.data());
  out->close();
}

TEST(ImageIo, AlphaNeitherDarkensNorChangesTheColourRead) {
  TempFolder dir;
  const std::vector<float> alphas = {0.0f, 0.5f, 1.0f};
  const float srgb[3] = {200.0f / 255.0f, 100.0f / 255.0f, 50.0f / 255.0f};
  write_rgba(dir.path("a.png"), srgb, alphas, false);
  const Image png = read_image(dir.path("a.png"));
  ASSERT_EQ(png.width, 3);
  for (int x = 0; x < 3; ++x) {
    EXPECT_EQ(linear_to_srgb8(png.pixels[x].x), 200) << "alpha " << alphas[x];
    EXPECT_EQ(linear_to_srgb8(png.pixels[x].y), 100) << "alpha " << alphas[x];
    EXPECT_EQ(linear_to_srgb8(png.pixels[x].z), 50) << "alpha " << alphas[x];
  }
  const float linear[3] = {0.75f, 0.25f, 2.0f};
  write_rgba(dir.path("a.exr"), linear, alphas, true);
  const Image exr = read_image(dir.path("a.exr"));
  ASSERT_EQ(exr.width, 3);
  for (int x = 0; x < 3; ++x)
    EXPECT_EQ(exr.pixels[x], glm::vec3(0.75f, 0.25f, 2.0f)) << "alpha " << alphas[x];
}

TEST(ImageIo, ExrKeepsLinearFloatsExactly) {
  TempFolder dir;
  Image image = gradient(5, 4);
  image.pixels[3] = {12.5f, 0.001f, 3.0f};  // beyond 1: HDR survives
  write_image(dir.path("g.exr"), image);
  const Image back = read_image(dir.path("g.exr"));
  ASSERT_EQ(back.pixels.size(), image.pixels.size());
  for (size_t i = 0; i < image.pixels.size(); ++i) EXPECT_EQ(back.pixels[i], image.pixels[i]);
}

TEST(ImageIo, FrameWrittenRowByRowIsTheResolvedImagesFile) {
  TempFolder dir;
  // 4 spp with different samples per pixel, so that the box resolve matters
  Frame frame = Frame::allocate(7, 5, 4, glm::vec3(0.0f), false, nullptr);
  for (size_t i = 0; i < frame.color.size(); ++i)
    frame.color[i] =
        glm::vec3(float(i % 11) / 10.0f, float(i % 4) / 3.0f, float(i) / float(frame.color.size()));
  for (const char* name : {"f.png", "f.exr"}) {
    SCOPED_TRACE(name);
    write_frame_color(dir.path(std::string("rows_") + name), frame);
    write_image(dir.path(std::string("whole_") + name), resolve_color(frame));
    const Image rows = read_image(dir.path(std::string("rows_") + name));
    const Image whole = read_image(dir.path(std::string("whole_") + name));
    ASSERT_EQ(rows.width, 7);
    ASSERT_EQ(rows.height, 5);
    ASSERT_EQ(rows.pixels.size(), whole.pixels.size());
    for (size_t i = 0; i < rows.pixels.size(); ++i) EXPECT_EQ(rows.pixels[i], whole.pixels[i]) << i;
  }
  // and the resolve itself: pixel (3, 2) is the mean of its four samples
  const Image exr = read_image(dir.path("rows_f.exr"));
  glm::vec3 sum(0.0f);
  for (int s = 0; s < 4; ++s) sum += frame.color[frame.index(3, 2, s)];
  EXPECT_EQ(exr.pixels[2 * 7 + 3], sum * 0.25f);
}

TEST(ImageIo, DepthAndIdBuffersAreWritable) {
  TempFolder dir;
  Frame frame = Frame::allocate(4, 2, 1, glm::vec3(0.0f), false, nullptr);
  frame.depth[1] = 2.5f;
  frame.triangle[1] = 7;
  write_depth_exr(dir.path("d.exr"), frame);
  const Image depth = read_image(dir.path("d.exr"));
  EXPECT_EQ(depth.pixels[1].x, 2.5f);
  EXPECT_TRUE(std::isinf(depth.pixels[0].x));
  write_image(dir.path("id.png"), id_image(frame));
  const Image ids = read_image(dir.path("id.png"));
  EXPECT_EQ(linear_to_srgb8(ids.pixels[0].x), 0);  // no triangle: black
  EXPECT_EQ(linear_to_srgb8(ids.pixels[1].y), linear_to_srgb8(id_color(7).y));
  const Image grey = depth_image(frame);
  EXPECT_GT(grey.pixels[1].x, 0.5f);
  EXPECT_EQ(grey.pixels[0].x, 0.0f);
}

TEST(ImageIo, RawIdsAndDepthsKeepOneChannelPerSample) {
  // What rvr render --id-out/--depth-out x.exr write and rvr compare --image reads back.
  TempFolder dir;
  Frame frame = Frame::allocate(3, 2, 4, glm::vec3(0.0f), false, nullptr);
  for (size_t i = 0; i < frame.sample_count(); ++i) {
    frame.triangle[i] = i % 5 == 0 ? kNoTriangle : uint32_t(i * 1000003u);  // all 32 bits
    frame.depth[i] = i % 5 == 0 ? std::numeric_limits<float>::infinity() : 0.5f + float(i);
  }
  write_id_exr(dir.path("i.exr"), frame);
  write_depth_exr(dir.path("d.exr"), frame);
  auto in = OIIO::ImageInput::open(dir.path("i.exr"));
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().nchannels, 4);
  EXPECT_EQ(in->spec().channel_name(1), "id1");
  EXPECT_EQ(in->spec().channelformat(0), OIIO::TypeDesc::UINT32);
  in->close();
  const std::vector<uint32_t> ids = read_id_exr(dir.path("i.exr"), 3, 2, 4);
  const std::vector<float> depth = read_depth_exr(dir.path("d.exr"), 3, 2, 4);
  EXPECT_TRUE(std::equal(ids.begin(), ids.end(), frame.triangle.begin()));
  EXPECT_TRUE(std::equal(depth.begin(), depth.end(), frame.depth.begin()));
  // the wrong size or sample count, and floats where ids belong, name the file and why
  testing::expect_input_error([&] { read_id_exr(dir.path("i.exr"), 4, 2, 4); },
                              {"i.exr", "is 3x2, the comparison renders 4x2"});
  testing::expect_input_error(
      [&] { read_depth_exr(dir.path("d.exr"), 3, 2, 1); },
      {"d.exr", "holds 4 float channels (Z0, Z1, Z2, Z3) in an EXR; at 1 spp it needs one"});
  testing::expect_input_error(
      [&] { read_id_exr(dir.path("d.exr"), 3, 2, 4); },
      {"d.exr", "id image holds 4 float channels (Z0, Z1, Z2, Z3) in an EXR",
       "expected an EXR of 32-bit unsigned triangle ids"});
}

// A file of another kind than the one asked for says what it holds and what was expected:
// ids or a picture where depths belong, ids where colour belongs.
TEST(ImageIo, AFileOfAnotherKindIsNamedForWhatItHolds) {
  TempFolder dir;
  Frame frame = Frame::allocate(3, 2, 1, glm::vec3(0.5f), false, nullptr);
  write_id_exr(dir.path("i.exr"), frame);
  write_image(dir.path("grey.png"), depth_image(frame));
  const OIIO::ImageSpec grey_spec(3, 2, 1, OIIO::TypeDesc::UINT8);
  auto grey = OIIO::ImageOutput::create(dir.path("y.png"));
  ASSERT_TRUE(grey && grey->open(dir.path("y.png"), grey_spec));
  const std::vector<uint8_t> bytes(6, 128);
  ASSERT_TRUE(grey->write_image(OIIO::TypeDesc::UINT8, bytes.data()));
  grey->close();
  testing::expect_input_error([&] { read_depth_exr(dir.path("y.png"), 3, 2, 1); },
                              {"y.png", "depth image holds 1 uint8 channel (Y) in a PNG",
                               "expected an EXR of float view depths"});
  testing::expect_input_error([&] { read_depth_exr(dir.path("grey.png"), 3, 2, 1); },
                              {"grey.png", "3 uint8 channels (R, G, B) in a PNG"});
  testing::expect_input_error([&] { read_depth_exr(dir.path("i.exr"), 3, 2, 1); },
                              {"i.exr", "depth image holds 1 uint channel (id) in an EXR"});
  testing::expect_input_error([&] { read_id_exr(dir.path("y.png"), 3, 2, 1); },
                              {"y.png", "id image holds 1 uint8 channel (Y) in a PNG"});
  testing::expect_input_error(
      [&] { read_image(dir.path("i.exr")); },
      {"i.exr", "holds 1 uint channel (id) in an EXR", "not colour; expected a colour image"});
  // what each kind is for still reads
  EXPECT_EQ(read_image(dir.path("y.png")).width, 3);
  EXPECT_EQ(read_id_exr(dir.path("i.exr"), 3, 2, 1).size(), 6u);
}

TEST(ImageIo, UnwritableAndUnreadablePathsAreErrors) {
  TempFolder dir;
  // a folder that is a file: unwritable for root too
  const std::string file = dir.write("file.txt", "x");
  testing::expect_input_error(
      [&] {
        write_image(file + "/x.png", Image{1, 1, {glm::vec3(0)}});
      },
      {"file.txt/x.png"});
  testing::expect_input_error([] { read_image("/nonexistent.png"); }, {"/nonexistent.png"});
  const std::string junk = dir.write("junk.png", "this is not a png");
  testing::expect_input_error([&] { read_image(junk); }, {"junk.png"});
}

TEST(ImageIo, UnknownExtensionsAreRefusedBeforeWriting) {
  testing::expect_input_error([] { check_image_format("out/x.xyz"); }, {"out/x.xyz", ".xyz"});
  testing::expect_input_error([] { check_image_format("out/x"); }, {"out/x", "no extension"});
  for (const char* name : {"x.png", "x.exr", "x.tif", "x.jpg"})
    EXPECT_NO_THROW(check_image_format(name));
}

// Seeded noise: no format compresses it below the small filesystem's size.
Image noise(int w, int h) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  Image image{w, h, {}};
  for (int i = 0; i < w * h; ++i)
    image.pixels.push_back({unit(random), unit(random), unit(random)});
  return image;
}

TEST(ImageIo, AFullFilesystemFailsNamingTheFileAndLeavesNothing) {
  testing::SmallFilesystem small;
  if (!small.mounted()) GTEST_SKIP() << small.reason();
  const Image image = noise(256, 256);
  for (const char* name : {"n.png", "n.exr"}) {
    testing::expect_input_error([&] { write_image(small.path(name), image); },
                                {small.path(name), std::strerror(ENOSPC)});
    EXPECT_EQ(small.folder().files(), std::vector<std::string>{}) << name;
  }
}

// OpenEXR stamps every file with the time it was written (the "capDate" header attribute:
// name, type "string", a 4-byte length, the text); blank it so that two files written in
// different seconds compare equal.
std::string without_capture_date(std::string bytes) {
  const std::string key("capDate\0string\0", 15);
  const size_t at = bytes.find(key);
  if (at == std::string::npos || at + key.size() + 4 > bytes.size()) return bytes;
  const size_t start = at + key.size() + 4;
  uint32_t length = 0;
  std::memcpy(&length, bytes.data() + at + key.size(), 4);
  for (size_t i = start; i < start + length && i < bytes.size(); ++i) bytes[i] = '-';
  return bytes;
}

TEST(ImageIo, WritingThroughATemporaryGivesOpenImageIOsOwnBytes) {
  // The bytes OpenImageIO writes when it opens the file by name itself, as write_image did
  // before it wrote through a temporary.
  TempFolder dir;
  const Image image = noise(33, 17);
  for (const char* name : {"png", "exr"}) {
    SCOPED_TRACE(name);
    const std::string ours = dir.path(std::string("ours.") + name);
    const std::string direct = dir.path(std::string("direct.") + name);
    write_image(ours, image);
    const bool linear = std::string(name) == "exr";
    auto out = OIIO::ImageOutput::create(direct);
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(image.width, image.height, 3,
                         linear ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", linear ? "Linear" : "sRGB");
    std::vector<uint8_t> bytes;
    for (const glm::vec3& p : image.pixels)
      for (int c = 0; c < 3; ++c) bytes.push_back(linear_to_srgb8(p[c]));
    ASSERT_TRUE(out->open(direct, spec));
    ASSERT_TRUE(linear ? out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data())
                       : out->write_image(OIIO::TypeDesc::UINT8, bytes.data()));
    ASSERT_TRUE(out->close());
    EXPECT_EQ(without_capture_date(read_file(ours)), without_capture_date(read_file(direct)));
    EXPECT_GT(read_file(ours).size(), 100u);
  }
}

}  // namespace
}  // namespace rvr

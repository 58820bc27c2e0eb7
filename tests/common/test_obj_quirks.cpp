// SPDX-License-Identifier: Apache-2.0
// What real exporters write, and files that are not OBJ at all: each
// quirk loads, with a warning where something is dropped (an error under --strict), and
// each non-OBJ file is an error naming it.
#include <gtest/gtest.h>

#include <cmath>

#include "common/image/image_file.h"
#include "common/scene/scene_loader.h"
#include "tests/common/expect_error.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

using testing::expect_input_error;
using testing::TempFolder;

constexpr const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
constexpr const char* kTexturedTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n";

std::string utf16(const std::string& ascii, bool big_endian, bool bom) {
  std::string out;
  if (bom) out += big_endian ? "\xFE\xFF" : "\xFF\xFE";
  for (char c : ascii) {
    if (big_endian) out += '\0';
    out += c;
    if (!big_endian) out += '\0';
  }
  return out;
}

// Every triangle the file streams.
std::vector<Triangle> streamed_triangles(const std::string& path) {
  StreamedScene streamed = open_scene_stream(path);
  std::vector<Triangle> out;
  streamed.triangles->for_each_chunk(8,
                                     [&](std::span<const Triangle> t, std::span<const uint32_t>) {
                                       out.insert(out.end(), t.begin(), t.end());
                                     });
  return out;
}

void expect_one_triangle(const Scene& scene) {
  ASSERT_EQ(scene.mesh.triangle_count(), 1u);
  EXPECT_EQ(scene.mesh.triangle(0).p[1], glm::vec3(1, 0, 0));
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(ObjQuirks, ByteOrderMarksAndUtf16AreDecoded) {
  TempFolder dir;
  expect_one_triangle(load_scene(dir.write("bom.obj", std::string("\xEF\xBB\xBF") + kTriangle)));
  for (bool big_endian : {false, true})
    for (bool bom : {false, true}) {
      SCOPED_TRACE(std::string(big_endian ? "UTF-16BE" : "UTF-16LE") + (bom ? " with BOM" : ""));
      expect_one_triangle(load_scene(dir.write("u16.obj", utf16(kTriangle, big_endian, bom))));
      const std::vector<Triangle> streamed = streamed_triangles(dir.path("u16.obj"));
      ASSERT_EQ(streamed.size(), 1u);
      EXPECT_EQ(streamed[0].p[1], glm::vec3(1, 0, 0));
    }
  // an MTL in UTF-16 too
  dir.write("m.mtl", utf16("newmtl red\nKd 1 0 0\n", false, true));
  const Scene scene =
      load_scene(dir.write("m.obj", std::string("mtllib m.mtl\nusemtl red\n") + kTriangle));
  EXPECT_EQ(scene.materials[scene.mesh.materials[0]].kd, glm::vec3(1, 0, 0));
}

TEST(ObjQuirks, PlusSignsTrailingCommentsAndNoLastNewlineLoad) {
  TempFolder dir;
  expect_one_triangle(
      load_scene(dir.write("plus.obj", "v +0 0 0\nv +1.0 +0 0\nv 0 +1e0 0\nf +1 2 3\n")));
  // tinyobjloader read the comment as a fourth corner, index 0
  expect_one_triangle(load_scene(dir.write("c.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 # one\n")));
  // streamed, that corner read the positions out of bounds
  const std::vector<Triangle> streamed = streamed_triangles(dir.path("c.obj"));
  ASSERT_EQ(streamed.size(), 1u);
  EXPECT_EQ(streamed[0].p[1], glm::vec3(1, 0, 0));
  expect_one_triangle(load_scene(dir.write("nonl.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3")));
  expect_one_triangle(
      load_scene(dir.write("crlf.obj", "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n")));
  expect_input_error([&] { load_scene(dir.write("pp.obj", "v ++1 0 0\n")); }, {"pp.obj:1", "++1"});
}

TEST(ObjQuirks, FilesThatAreNotObjTextAreErrorsNamingThem) {
  TempFolder dir;
  std::string random;
  uint32_t state = 12345;
  for (int i = 0; i < 4096; ++i) random += char((state = state * 1664525u + 1013904223u) >> 24);
  expect_input_error([&] { load_scene(dir.write("random.obj", random)); },
                     {"random.obj:", "is not text"});
  expect_input_error([&] { load_scene(dir.write("zero.obj", "")); }, {"zero.obj", "empty"});
  expect_input_error(
      [&] { load_scene(dir.write("nul.obj", std::string("v 0 0 0\n\0\0\0\n", 12))); },
      {"nul.obj:2", "0x00"});
  expect_input_error([&] { load_scene(dir.write("faceless.obj", "v 0 0 0\nv 1 0 0\n")); },
                     {"faceless.obj", "no faces", "2 vertices"});
  expect_input_error([&] { open_scene_stream(dir.write("faceless.obj", "# nothing\n")); },
                     {"faceless.obj", "no faces"});
  expect_input_error(
      [&] { load_scene(dir.write("bad16.obj", std::string("\xFF\xFEv\0 \0\x00\xD8", 8))); },
      {"bad16.obj", "UTF-16"});
}

TEST(ObjQuirks, ConcaveFacesAreEarClippedLoadedOrStreamed) {
  // An arrowhead, counter-clockwise; a fan from vertex 1 would cover the notch at vertex 2.
  TempFolder dir;
  const std::string obj = dir.write("arrow.obj", "v 0 0 0\nv 1 1 0\nv 2 0 0\nv 1 3 0\nf 1 2 3 4\n");
  const Scene scene = load_scene(obj);
  ASSERT_EQ(scene.mesh.triangle_count(), 2u);
  for (size_t t = 0; t < 2; ++t) {
    const Triangle tri = scene.mesh.triangle(t);
    EXPECT_GT(glm::cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]).z, 0.0f) << t;
    const glm::vec3 centroid = (tri.p[0] + tri.p[1] + tri.p[2]) / 3.0f;
    EXPECT_GT(centroid.y, 1.0f - std::abs(centroid.x - 1.0f))
        << "triangle " << t << " in the notch";
  }
  StreamedScene streamed = open_scene_stream(obj);
  size_t seen = 0;
  streamed.triangles->for_each_chunk(
      16, [&](std::span<const Triangle> tris, std::span<const uint32_t> ids) {
        for (size_t k = 0; k < tris.size(); ++k, ++seen)
          for (int c = 0; c < 3; ++c) EXPECT_EQ(tris[k].p[c], scene.mesh.triangle(ids[k]).p[c]);
      });
  EXPECT_EQ(seen, 2u);
}

TEST(ObjQuirks, FacesOfMoreThan255VerticesLoad) {
  // tinyobjloader keeps a face's vertex count in a byte; we read faces ourselves.
  TempFolder dir;
  std::string text;
  const int n = 300;
  for (int i = 0; i < n; ++i)
    text += "v " + std::to_string(std::cos(i * 6.2831853 / n)) + " " +
            std::to_string(std::sin(i * 6.2831853 / n)) + " 0\n";
  text += "f";
  for (int i = 1; i <= n; ++i) text += " " + std::to_string(i);
  const Scene scene = load_scene(dir.write("disc.obj", text + "\n"));
  EXPECT_EQ(scene.mesh.triangle_count(), size_t(n - 2));
}

TEST(ObjQuirks, WindowsSeparatorsAndOtherCaseFindTheTexture) {
  TempFolder dir;
  std::filesystem::create_directories(dir.path("Textures"));
  write_image(dir.path("Textures/wood.png"), Image{1, 1, {glm::vec3(1, 0, 0)}});
  dir.write("Model.MTL", "newmtl wood\nmap_Kd .\\textures\\WOOD.png\n");
  const Scene scene = load_scene(
      dir.write("m.obj", std::string("mtllib model.mtl\nusemtl wood\n") + kTexturedTriangle));
  ASSERT_EQ(scene.textures.size(), 1u);
  EXPECT_EQ(scene.materials[scene.mesh.materials[0]].kd_texture, 0);
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(ObjQuirks, AbsoluteTexturePathsFromAnotherMachineFallBackToTheFileBesideIt) {
  TempFolder dir;
  write_image(dir.path("wood.png"), Image{1, 1, {glm::vec3(1, 0, 0)}});
  for (const char* written : {"C:\\Users\\me\\Desktop\\wood.png", "/home/me/models/wood.png"}) {
    SCOPED_TRACE(written);
    dir.write("a.mtl", std::string("newmtl wood\nmap_Kd ") + written + "\n");
    const std::string obj =
        dir.write("a.obj", std::string("mtllib a.mtl\nusemtl wood\n") + kTexturedTriangle);
    const Scene scene = load_scene(obj);
    ASSERT_EQ(scene.textures.size(), 1u);
    EXPECT_EQ(scene.textures[0].texels[0], glm::vec3(1, 0, 0));
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_NE(scene.warnings[0].find("is not on this machine; using "), std::string::npos)
        << scene.warnings[0];
    expect_input_error([&] { load_scene(obj, LoadOptions{true}); }, {"not on this machine"});
  }
  // A relative name that is not there stays a missing texture.
  dir.write("b.mtl", "newmtl wood\nmap_Kd textures/nowhere/wood.png\n");
  const Scene missing = load_scene(
      dir.write("b.obj", std::string("mtllib b.mtl\nusemtl wood\n") + kTexturedTriangle));
  EXPECT_TRUE(missing.textures.empty());
}

TEST(ObjQuirks, AbsoluteMaterialLibraryPathsFromAnotherMachineFallBackToTheFileBesideIt) {
  TempFolder dir;
  dir.write("wood.mtl", "newmtl wood\nKd 0 0 1\n");
  for (const char* written : {"C:\\Users\\me\\Desktop\\wood.mtl", "/home/me/models/wood.mtl"}) {
    SCOPED_TRACE(written);
    const std::string obj =
        dir.write("a.obj", std::string("mtllib ") + written + "\nusemtl wood\n" + kTriangle);
    const Scene scene = load_scene(obj);
    EXPECT_EQ(scene.materials[scene.mesh.materials[0]].kd, glm::vec3(0, 0, 1));
    ASSERT_EQ(scene.warnings.size(), 1u);
    EXPECT_NE(scene.warnings[0].find("a.obj:1: material library path '" + std::string(written) +
                                     "' is not on this machine; using "),
              std::string::npos)
        << scene.warnings[0];
    EXPECT_EQ(open_scene_stream(obj).environment.warnings, scene.warnings);
    expect_input_error([&] { load_scene(obj, LoadOptions{true}); }, {"not on this machine"});
  }
  // A library of that name is not beside it either: not found, as before.
  expect_input_error(
      [&] {
        load_scene(dir.write("b.obj", std::string("mtllib /home/me/other.mtl\n") + kTriangle));
      },
      {"b.obj:1: material library '/home/me/other.mtl' not found"});
}

// A texture is mapped through texture coordinates: the faces of a textured material that have
// none are drawn in one colour of it, which is said (and a stream, which keeps none, says so).
TEST(ObjQuirks, TexturedFacesWithoutTextureCoordinatesAreAWarningNamingTheFirst) {
  TempFolder dir;
  write_image(dir.path("wood.png"), Image{1, 1, {glm::vec3(1, 0, 0)}});
  dir.write("t.mtl", "newmtl wood\nmap_Kd wood.png\nnewmtl plain\nKd 1 1 1\n");
  const std::string obj =
      dir.write("t.obj",
                "mtllib t.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nusemtl plain\nf 1 2 3\n"
                "usemtl wood\nf 1/1 2/1 3/1\nf 1 2 3\nf 1/1 2 3/1\n");
  const Scene scene = load_scene(obj);
  ASSERT_EQ(scene.mesh.triangle_count(), 4u);
  ASSERT_EQ(scene.warnings.size(), 1u);  // the plain material's face needs no uv
  EXPECT_NE(scene.warnings[0].find("t.obj:10: 2 faces of textured material 'wood' have no "
                                   "texture coordinates (vt)"),
            std::string::npos)
      << scene.warnings[0];
  expect_input_error([&] { load_scene(obj, LoadOptions{true}); }, {"t.obj:10", "--strict"});
  const std::vector<std::string> streamed = open_scene_stream(obj).environment.warnings;
  ASSERT_EQ(streamed.size(), 2u);
  EXPECT_EQ(streamed[0], scene.warnings[0]);
  EXPECT_NE(streamed[1].find("material 'wood' is textured, but a stream keeps no texture "
                             "coordinates"),
            std::string::npos)
      << streamed[1];
  // Every face with its uvs: nothing to say.
  EXPECT_TRUE(load_scene(dir.write("uv.obj",
                                   std::string("mtllib t.mtl\nusemtl wood\n") + kTexturedTriangle))
                  .warnings.empty());
}

TEST(ObjQuirks, CrOnlyLineEndsReadLineByLine) {
  TempFolder dir;
  const Scene scene =
      load_scene(dir.write("cr.obj", "v 0 0 0\rv 1 0 0\rv 0 1 0\rv 1 1 0\rf 1 2 3\rf 2 4 3\r"));
  EXPECT_EQ(scene.mesh.triangle_count(), 2u);
  // CRLF ends one line each, not two.
  expect_input_error(
      [&] { load_scene(dir.write("crlf.obj", "v 0 0 0\r\nv 1 0 0\r\nv 0 1 x\r\nf 1 2 3\r\n")); },
      {"crlf.obj:3:"});
}

TEST(ObjQuirks, WhatIsNotDrawnIsAWarningNamingTheLine) {
  TempFolder dir;
  dir.write("m.mtl", "newmtl a\nKd 1 0\nnewmtl a\nKd 0 1 0\n");
  const std::string obj =
      dir.write("m.obj", std::string("mtllib m.mtl\nusemtl a\nv 0 0 0 1 0 0\nv 1 0 0 1 0 0\n") +
                             "v 0 1 0\nf 1 2 3\n");
  const Scene scene = load_scene(obj);
  // The first definition of 'a' is used, with blue read as 0.
  EXPECT_EQ(scene.materials[scene.mesh.materials[0]].kd, glm::vec3(1, 0, 0));
  ASSERT_EQ(scene.warnings.size(), 3u);
  std::string all;
  for (const std::string& w : scene.warnings) all += w + "\n";
  EXPECT_NE(all.find("m.obj:3: 2 vertices carry colours"), std::string::npos) << all;
  EXPECT_NE(all.find("m.mtl:2: Kd 1 0 has two numbers; read as 1 0 0"), std::string::npos) << all;
  EXPECT_NE(all.find("m.mtl:3: material 'a' is defined again (first at line 1)"), std::string::npos)
      << all;
  expect_input_error([&] { load_scene(obj, LoadOptions{true}); }, {"--strict"});
}

TEST(ObjQuirks, NamesWithSpacesLoad) {
  TempFolder dir;
  write_image(dir.path("my wood.png"), Image{1, 1, {glm::vec3(0, 1, 0)}});
  dir.write("my materials.mtl", "newmtl light wood\nKd 0 1 0\nmap_Kd my wood.png\n");
  const Scene scene = load_scene(dir.write(
      "m.obj", std::string("mtllib my materials.mtl\nusemtl light wood\n") + kTexturedTriangle));
  const Material& m = scene.materials[scene.mesh.materials[0]];
  EXPECT_EQ(m.name, "light wood");
  EXPECT_EQ(m.kd_texture, 0);
  // Two libraries on one line still work.
  dir.write("a.mtl", "newmtl a\nKd 1 0 0\n");
  dir.write("b.mtl", "newmtl b\nKd 0 0 1\n");
  const Scene two =
      load_scene(dir.write("two.obj", std::string("mtllib a.mtl b.mtl\nusemtl b\n") + kTriangle));
  EXPECT_EQ(two.materials[two.mesh.materials[0]].kd, glm::vec3(0, 0, 1));
}

TEST(ObjQuirks, AMissingTextureIsAWarningAndKdIsUsed) {
  TempFolder dir;
  dir.write("t.mtl", "newmtl t\nKd 0.25 0.5 0.75\nmap_Kd nowhere.png\n");
  const std::string obj =
      dir.write("t.obj", std::string("mtllib t.mtl\nusemtl t\n") + kTexturedTriangle);
  const Scene scene = load_scene(obj);
  const Material& m = scene.materials[scene.mesh.materials[0]];
  EXPECT_EQ(m.kd_texture, -1);
  EXPECT_EQ(m.kd, glm::vec3(0.25f, 0.5f, 0.75f));
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_NE(scene.warnings[0].find("t.mtl: material 't': texture 'nowhere.png' not found"),
            std::string::npos)
      << scene.warnings[0];
  EXPECT_EQ(open_scene_stream(obj).environment.warnings, scene.warnings);
  expect_input_error([&] { load_scene(obj, LoadOptions{true}); }, {"nowhere.png", "--strict"});
  expect_input_error([&] { open_scene_stream(obj, LoadOptions{true}); },
                     {"nowhere.png", "--strict"});
}

TEST(ObjQuirks, UsemtlWithoutMtllibIsTheDefaultMaterialWithAWarning) {
  TempFolder dir;
  const std::string obj =
      dir.write("u.obj", std::string("usemtl red\n") + kTriangle + "usemtl red\n");
  const Scene scene = load_scene(obj);
  EXPECT_EQ(scene.mesh.materials[0], 0u);
  ASSERT_EQ(scene.warnings.size(), 1u);  // once, not per usemtl
  EXPECT_NE(scene.warnings[0].find("u.obj:1: usemtl 'red' with no mtllib"), std::string::npos);
  expect_input_error([&] { load_scene(obj, LoadOptions{true}); }, {"u.obj:1", "--strict"});
}

TEST(ObjQuirks, LinesAndPointsAreDroppedWithAWarning) {
  TempFolder dir;
  const Scene scene = load_scene(dir.write("l.obj", std::string(kTriangle) + "l 1 2\np 3\n"));
  EXPECT_EQ(scene.mesh.triangle_count(), 1u);
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_NE(scene.warnings[0].find("2 line and point statements"), std::string::npos);
}

TEST(ObjQuirks, MtlValuesMustBeFiniteAndNotNegative) {
  TempFolder dir;
  const std::string obj = dir.write("m.obj", std::string("mtllib m.mtl\nusemtl m\n") + kTriangle);
  for (const char* bad : {"Kd nan 0 0", "Kd 1 inf 0", "Ks -1 0 0", "Ns -5", "d abc", "Kd"}) {
    SCOPED_TRACE(bad);
    dir.write("m.mtl", std::string("newmtl m\n") + bad + "\n");
    expect_input_error([&] { load_scene(obj); }, {"m.mtl:2"});
  }
}

}  // namespace
}  // namespace rvr

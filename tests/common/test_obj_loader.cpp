// SPDX-License-Identifier: Apache-2.0
// OBJ + MTL loading: polygons, normals, materials, textures, and every kind of bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "common/image/image_file.h"
#include "common/scene/obj_loader.h"
#include "common/scene/obj_text.h"
#include "common/scene/scene_loader.h"
#include "common/util/error.h"
#include "common/view/camera.h"
#include "tests/common/expect_error.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

using testing::expect_input_error;
using testing::TempFolder;

// A unit square as one quad, and a pentagon, without normals:
//   3---2
//   |   |      a quad -> 2 triangles, a pentagon -> 3 (fans from the first vertex)
//   0---1
constexpr const char* kQuadAndPentagon = R"(# test
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 3 0 0
v 4 0 0
v 4.5 1 0
v 3.5 2 0
v 2.5 1 0
f 1 2 3 4
f 5 6 7 8 9
)";

TEST(ObjLoader, QuadsAndNgonsAreFanTriangulated) {
  TempFolder dir;
  const Scene scene = load_scene(dir.write("shapes.obj", kQuadAndPentagon));
  ASSERT_EQ(scene.mesh.triangle_count(), 5u);
  EXPECT_EQ(scene.mesh.positions[scene.mesh.indices[0][0]], glm::vec3(0, 0, 0));
  // Every triangle keeps the polygon's counter-clockwise winding (+z normal).
  for (size_t t = 0; t < scene.mesh.triangle_count(); ++t) {
    const Triangle tri = scene.mesh.triangle(t);
    EXPECT_GT(glm::cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]).z, 0.0f) << t;
  }
}

// A flat model seen by the automatic camera: face-on along the axis it is flat in, so that
// its polygon covers the middle of the image instead of standing edge-on.
TEST(ObjLoader, TheAutomaticCameraSeesAFlatModelFaceOn) {
  TempFolder dir;
  const struct {
    const char* name;
    const char* obj;
    glm::vec3 toward_eye;
  } cases[] = {
      {"x.obj", "v 3 0 0\nv 3 2 0\nv 3 2 1\nv 3 0 1\nf 1 2 3 4\n", {1, 0, 0}},
      {"y.obj", "v 0 -1 0\nv 2 -1 0\nv 2 -1 1\nv 0 -1 1\nf 1 2 3 4\n", {0, 1, 0}},
      {"z.obj", "v 0 0 5\nv 2 0 5\nv 2 1 5\nv 0 1 5\nf 1 2 3 4\n", {0, 0, 1}},
      // A near-cube (the bunny's proportions) keeps the view along z.
      {"box.obj", "v -1 -1 -0.78\nv 1 1 0.78\nv 1 -1 0\nf 1 2 3\n", {0, 0, 1}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    Scene scene = load_scene(dir.write(c.name, c.obj));
    scene.camera.width = 64;
    scene.camera.height = 64;
    const glm::vec3 view = glm::normalize(scene.camera.eye - scene.camera.target);
    EXPECT_NEAR(glm::dot(view, c.toward_eye), 1.0f, 1e-6f);
    const Camera camera(scene.camera);
    // The middle of the model projects to the middle of the image, its corners apart.
    const glm::vec2 centre = camera.project_to_raster(scene.bounds().center());
    EXPECT_NEAR(centre.x, 32.0f, 1e-3f);
    EXPECT_NEAR(centre.y, 32.0f, 1e-3f);
    const glm::vec2 lo = camera.project_to_raster(scene.bounds().lo);
    const glm::vec2 hi = camera.project_to_raster(scene.bounds().hi);
    EXPECT_GT(std::abs(hi.x - lo.x) * std::abs(hi.y - lo.y), 1.0f) << "seen edge-on";
  }
}

TEST(ObjLoader, MissingNormalsAreGeneratedSmooth) {
  TempFolder dir;
  const Scene scene = load_scene(dir.write("shapes.obj", kQuadAndPentagon));
  for (const glm::vec3& n : scene.mesh.normals) {
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
    EXPECT_NEAR(n.z, 1.0f, 1e-5f);  // every face is in z = 0, counter-clockwise
  }
  // A tent: two faces meeting at a ridge get the average normal on the ridge.
  const Scene tent =
      load_scene(dir.write("tent.obj",
                           "v 0 0 0\nv 1 1 0\nv 2 0 0\nv 0 0 -1\nv 1 1 -1\nv 2 0 -1\n"
                           "f 1 2 5 4\nf 2 3 6 5\n"));
  for (size_t v = 0; v < tent.mesh.vertex_count(); ++v)
    if (tent.mesh.positions[v].y == 1.0f) {
      EXPECT_NEAR(tent.mesh.normals[v].x, 0.0f, 1e-5f);
      EXPECT_NEAR(tent.mesh.normals[v].y, 1.0f, 1e-5f);
    }
}

TEST(ObjLoader, FileNormalsAndUvsAreKept) {
  TempFolder dir;
  const Scene scene = load_scene(dir.write("tri.obj",
                                           "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                           "vn 0 0 2\nf 1/1/1 2/2/1 3/3/1\n"));
  ASSERT_EQ(scene.mesh.triangle_count(), 1u);
  const Triangle t = scene.mesh.triangle(0);
  EXPECT_EQ(t.n[0], glm::vec3(0, 0, 1));  // normalised
  EXPECT_EQ(t.uv[1], glm::vec2(1, 0));
  EXPECT_EQ(t.uv[2], glm::vec2(0, 1));
}

TEST(ObjLoader, MaterialsComeFromTheMtl) {
  TempFolder dir;
  dir.write("m.mtl", "newmtl red\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 20\nnewmtl blue\nKd 0 0 1\n");
  const Scene scene = load_scene(dir.write("m.obj",
                                           "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                           "usemtl blue\nf 1 2 3\nusemtl red\nf 2 4 3\n"));
  ASSERT_EQ(scene.mesh.triangle_count(), 2u);
  const Material& first = scene.materials[scene.mesh.materials[0]];
  const Material& second = scene.materials[scene.mesh.materials[1]];
  EXPECT_EQ(first.name, "blue");
  EXPECT_EQ(first.kd, glm::vec3(0, 0, 1));
  EXPECT_EQ(second.name, "red");
  EXPECT_EQ(second.ks, glm::vec3(0.5f));
  EXPECT_EQ(second.ns, 20.0f);
}

TEST(ObjLoader, TexturesResolveAgainstTheObjFolder) {
  TempFolder dir;
  Image checker{
      2, 2, {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(1, 1, 1)}};
  std::filesystem::create_directories(dir.path("model/tex"));
  write_image(dir.path("model/tex/checker.png"), checker);
  dir.write("model/t.mtl", "newmtl textured\nKd 1 1 1\nmap_Kd tex/checker.png\n");
  const Scene scene = load_scene(dir.write("model/t.obj",
                                           "mtllib t.mtl\nusemtl textured\nv 0 0 0\nv 1 0 0\n"
                                           "v 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n"));
  ASSERT_EQ(scene.textures.size(), 1u);
  EXPECT_EQ(scene.textures[0].width, 2);
  EXPECT_NEAR(scene.textures[0].texels[0].x, 1.0f, 1e-6f);  // top-left texel is red
  EXPECT_EQ(scene.materials[scene.mesh.materials[0]].kd_texture, 0);
}

TEST(ObjLoader, MissingMaterialLibraryIsAnError) {
  TempFolder dir;
  const std::string obj =
      dir.write("t.obj", "mtllib absent.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  expect_input_error([&] { load_scene(obj); }, {"t.obj", "absent.mtl"});
}

TEST(ObjLoader, NoTextureCoordinatesIsFine) {
  TempFolder dir;
  const Scene scene = load_scene(dir.write("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_EQ(scene.mesh.triangle(0).uv[2], glm::vec2(0.0f));
  EXPECT_TRUE(scene.textures.empty());
}

TEST(ObjLoader, NegativeIndicesCountFromTheEnd) {
  TempFolder dir;
  const Scene scene = load_scene(dir.write("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n"));
  ASSERT_EQ(scene.mesh.triangle_count(), 1u);
  EXPECT_EQ(scene.mesh.triangle(0).p[1], glm::vec3(1, 0, 0));
}

TEST(ObjLoader, BareObjGetsACameraThatFramesIt) {
  TempFolder dir;
  const Scene scene =
      load_scene(dir.write("t.obj", "v 10 10 10\nv 12 10 10\nv 10 12 10\nf 1 2 3\n"));
  const Camera camera(scene.camera);
  for (const glm::vec3& p : scene.mesh.positions) {
    const glm::vec2 r = camera.project_to_raster(p);
    EXPECT_GE(r.x, 0.0f);
    EXPECT_LE(r.x, float(camera.width()));
    EXPECT_GE(r.y, 0.0f);
    EXPECT_LE(r.y, float(camera.height()));
    EXPECT_GT(camera.depth_of(p), scene.camera.near);
    EXPECT_LT(camera.depth_of(p), scene.camera.far);
  }
  EXPECT_TRUE(scene.lights.empty());  // the headlight
}

TEST(ObjLoader, MissingFileIsAnError) {
  expect_input_error([] { load_scene("/nonexistent/model.obj"); },
                     {"/nonexistent/model.obj", "no such file"});
}

TEST(ObjLoader, MalformedNumberNamesFileAndLine) {
  TempFolder dir;
  const std::string obj = dir.write("bad.obj", "v 0 0 0\nv 1 abc 0\nv 0 1 0\nf 1 2 3\n");
  expect_input_error([&] { load_scene(obj); }, {"bad.obj:2", "abc"});
}

TEST(ObjLoader, NanAndInfVerticesAreRefused) {
  TempFolder dir;
  for (const char* bad : {"nan", "inf", "-inf", "1e999"}) {
    const std::string obj =
        dir.write("bad.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 ") + bad + " 0\nf 1 2 3\n");
    expect_input_error([&] { load_scene(obj); }, {"bad.obj:3", bad});
  }
}

TEST(ObjLoader, HugeCoordinatesAreRefused) {
  TempFolder dir;
  const std::string obj = dir.write("huge.obj", "v 0 0 0\nv 1e20 0 0\nv 0 1 0\nf 1 2 3\n");
  expect_input_error([&] { load_scene(obj); }, {"huge.obj:2", "range"});
  // 1e13 is finite in float, but the watertight test's scaled distance (the cube of it)
  // would not be: refused too.
  const std::string big =
      dir.write("big.obj", "v -1e13 -1e13 -5\nv 1e13 -1e13 -5\nv 0 1e13 -5\nf 1 2 3\n");
  expect_input_error([&] { load_scene(big); }, {"big.obj:1", "range"});
}

TEST(ObjLoader, NonObjMeshSourcesAreRefused) {
  TempFolder dir;
  Scene scene;
  LoadWarnings warnings;
  expect_input_error([&] { load_obj(dir.write("a.ply", "ply\n"), scene, warnings); },
                     {"a.ply", ".obj"});
  expect_input_error([&] { load_obj(dir.path(""), scene, warnings); }, {"not a file"});
}

TEST(ObjLoader, BadFacesAreRefused) {
  TempFolder dir;
  expect_input_error(
      [&] { load_scene(dir.write("a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")); },
      {"a.obj:4", "out of range"});
  expect_input_error([&] { load_scene(dir.write("b.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n")); },
                     {"b.obj:3", "three"});
  expect_input_error(
      [&] { load_scene(dir.write("c.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 x 3\n")); },
      {"c.obj:4", "'x'"});
  expect_input_error(
      [&] { load_scene(dir.write("d.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n")); },
      {"d.obj:4", "texture coordinate"});
}

TEST(ObjLoader, FacesBeyondTheLimitAreRefused) {
  // Ear clipping's cost grows with the square of a concave face: kMaxFaceVertices bounds it.
  TempFolder dir;
  std::string text;
  for (int i = 0; i <= kMaxFaceVertices; ++i)
    text += "v " + std::to_string(std::cos(i * 0.0015)) + " " +
            std::to_string(std::sin(i * 0.0015)) + " 0\n";
  text += "f";
  for (int i = 1; i <= kMaxFaceVertices + 1; ++i) text += " " + std::to_string(i);
  text += "\n";
  expect_input_error([&] { load_scene(dir.write("big.obj", text)); },
                     {"big.obj:4098", "4097 vertices", "at most 4096"});
}

TEST(ObjLoader, TrailingCommentsAreAllowed) {
  TempFolder dir;
  const Scene scene =
      load_scene(dir.write("c.obj", "v 0 0 0 # origin\nv 1 0 0  # x\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_EQ(scene.mesh.triangle_count(), 1u);
}

// A '#' glued to a face line (a case tests/fuzz found): tinyobjloader's reader would read on
// past it and see a fourth corner whose indices the file does not define. Our reader ends the
// line at the '#', loaded and streamed alike: one triangle.
TEST(ObjLoader, AGluedCommentEndsTheFaceLoadedOrStreamed) {
  TempFolder dir;
  const std::string obj =
      dir.write("glued.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1# 4/4/18\n");
  EXPECT_EQ(load_scene(obj).mesh.triangle_count(), 1u);
  StreamedScene streamed = open_scene_stream(obj);
  size_t streamed_count = 0;
  streamed.triangles->for_each_chunk(
      16,
      [&](std::span<const Triangle> t, std::span<const uint32_t>) { streamed_count += t.size(); });
  EXPECT_EQ(streamed_count, 1u);
}

TEST(ObjLoader, UndefinedMaterialsAreErrorsLoadedOrStreamed) {
  TempFolder dir;
  dir.write("m.mtl", "newmtl red\nKd 1 0 0\n");
  const std::string obj =
      dir.write("m.obj", "mtllib m.mtl\nusemtl blue\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  expect_input_error([&] { load_scene(obj); }, {"m.obj", "blue"});
  expect_input_error([&] { open_scene_stream(obj); }, {"m.obj", "blue"});
}

TEST(ObjLoader, StreamYieldsTheSameTrianglesInTheSameOrder) {
  TempFolder dir;
  const std::string obj = dir.write("shapes.obj", kQuadAndPentagon);
  const Scene scene = load_scene(obj);
  StreamedScene streamed = open_scene_stream(obj);
  EXPECT_EQ(streamed.triangles->size_hint(), scene.mesh.triangle_count());
  size_t seen = 0;
  streamed.triangles->for_each_chunk(
      2, [&](std::span<const Triangle> tris, std::span<const uint32_t> ids) {
        EXPECT_LE(tris.size(), 2u);
        for (size_t k = 0; k < tris.size(); ++k) {
          ASSERT_EQ(ids[k], seen);
          const Triangle expected = scene.mesh.triangle(ids[k]);
          for (int c = 0; c < 3; ++c) EXPECT_EQ(tris[k].p[c], expected.p[c]);
          ++seen;
        }
      });
  EXPECT_EQ(seen, scene.mesh.triangle_count());
  EXPECT_EQ(streamed.environment.camera.eye, scene.camera.eye);
  EXPECT_EQ(streamed.environment.bounds().hi, scene.bounds().hi);
}

}  // namespace
}  // namespace rvr

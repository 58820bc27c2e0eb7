// SPDX-License-Identifier: Apache-2.0
// JSON scene files: every field of docs/scene-format.md, and every error.
#include <gtest/gtest.h>

#include "common/scene/scene_loader.h"
#include "tests/common/expect_error.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

using testing::expect_input_error;
using testing::TempFolder;

constexpr const char* kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

TEST(JsonScene, EveryFieldIsRead) {
  TempFolder dir;
  dir.write("models/tri.obj", kTriangleObj);
  const std::string path = dir.write("scene.json", R"({
    "meshes": [
      {"source": "models/tri.obj", "translate": [10, 0, 0], "scale": 2,
       "material": {"name": "gold", "kd": [0.8, 0.6, 0.2], "ks": [0.5, 0.5, 0.5], "ns": 50}},
      {"source": "gen:sphere?tris=100", "rotate": {"axis": [0, 0, 1], "degrees": 90}, "scale": [1, 2, 3]}
    ],
    "camera": {"eye": [0, 0, 10], "target": [1, 2, 3], "up": [0, 1, 0], "fov": 30, "near": 0.5, "far": 50},
    "lights": [
      {"type": "point", "position": [1, 2, 3], "color": [1, 0.5, 0.25], "intensity": 4},
      {"type": "directional", "direction": [0, -2, 0]}
    ],
    "background": [0.1, 0.2, 0.3],
    "shading": "gouraud"
  })");
  const Scene scene = load_scene(path);
  ASSERT_EQ(scene.parts.size(), 2u);
  EXPECT_EQ(scene.parts[0].triangle_count, 1u);
  EXPECT_EQ(scene.parts[1].first_triangle, 1u);
  // translate * scale: (1, 0, 0) -> (12, 0, 0)
  EXPECT_EQ(scene.mesh.triangle(0).p[1], glm::vec3(12, 0, 0));
  const Material& gold = scene.materials[scene.mesh.materials[0]];
  EXPECT_EQ(gold.name, "gold");
  EXPECT_EQ(gold.kd, glm::vec3(0.8f, 0.6f, 0.2f));
  EXPECT_EQ(gold.ns, 50.0f);
  // scale (1, 2, 3), then rotate 90 degrees about z: the north pole (0, 1, 0) -> (-2, 0, 0)
  const glm::vec3 pole = scene.mesh.positions[scene.mesh.indices[1][0]];
  EXPECT_NEAR(pole.x, -2.0f, 1e-5f);
  EXPECT_NEAR(pole.y, 0.0f, 1e-5f);
  EXPECT_EQ(scene.camera.eye, glm::vec3(0, 0, 10));
  EXPECT_EQ(scene.camera.target, glm::vec3(1, 2, 3));
  EXPECT_EQ(scene.camera.fov_y_degrees, 30.0f);
  EXPECT_EQ(scene.camera.near, 0.5f);
  EXPECT_EQ(scene.camera.far, 50.0f);
  ASSERT_EQ(scene.lights.size(), 2u);
  EXPECT_EQ(scene.lights[0].type, Light::Type::Point);
  EXPECT_EQ(scene.lights[0].intensity, 4.0f);
  EXPECT_EQ(scene.lights[0].color, glm::vec3(1, 0.5f, 0.25f));
  EXPECT_EQ(scene.lights[1].direction, glm::vec3(0, -1, 0));  // normalised
  EXPECT_EQ(scene.background, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(scene.shading, ShadingMode::Gouraud);
}

TEST(JsonScene, DefaultsFrameTheSceneWithAHeadlight) {
  TempFolder dir;
  dir.write("tri.obj", kTriangleObj);
  const Scene scene = load_scene(dir.write("s.json", R"({"meshes": [{"source": "tri.obj"}]})"));
  EXPECT_TRUE(scene.lights.empty());
  EXPECT_EQ(scene.shading, ShadingMode::Phong);
  const Camera camera(scene.camera);
  EXPECT_GT(camera.depth_of({0.5f, 0.5f, 0.0f}), scene.camera.near);
}

TEST(JsonScene, SyntaxErrorNamesTheLine) {
  TempFolder dir;
  const std::string path =
      dir.write("bad.json", "{\n  \"meshes\": [\n    {\"source\": \"x.obj\",}\n  ]\n}\n");
  expect_input_error([&] { load_scene(path); }, {"bad.json:3", "invalid JSON"});
}

TEST(JsonScene, UnknownFieldsAreErrorsNotIgnored) {
  TempFolder dir;
  dir.write("tri.obj", kTriangleObj);
  expect_input_error(
      [&] {
        load_scene(dir.write("a.json", R"({"meshes": [{"source": "tri.obj"}], "camra": {}})"));
      },
      {"a.json", "unknown field 'camra'", "camera"});
  expect_input_error(
      [&] {
        load_scene(dir.write("b.json", R"({"meshes": [{"source": "tri.obj", "scael": 2}]})"));
      },
      {"b.json", "meshes[0]", "'scael'"});
}

TEST(JsonScene, WrongTypesNameTheField) {
  TempFolder dir;
  dir.write("tri.obj", kTriangleObj);
  expect_input_error(
      [&] {
        load_scene(dir.write("a.json",
                             R"({"meshes": [{"source": "tri.obj"}], "camera": {"eye": [1, 2]}})"));
      },
      {"a.json", "camera.eye", "3 numbers"});
  expect_input_error(
      [&] {
        load_scene(dir.write("b.json",
                             R"({"meshes": [{"source": "tri.obj"}], "camera": {"fov": "wide"}})"));
      },
      {"b.json", "camera.fov", "number"});
  expect_input_error([&] { load_scene(dir.write("c.json", R"({"meshes": "tri.obj"})")); },
                     {"c.json", "meshes"});
  expect_input_error([&] { load_scene(dir.write("d.json", R"({"meshes": []})")); },
                     {"d.json", "meshes"});
  expect_input_error([&] { load_scene(dir.write("e.json", R"([1, 2])")); }, {"e.json", "object"});
}

TEST(JsonScene, BadValuesAreErrors) {
  TempFolder dir;
  dir.write("tri.obj", kTriangleObj);
  auto scene_with = [&](const std::string& name, const std::string& extra) {
    return dir.write(name, R"({"meshes": [{"source": "tri.obj"}], )" + extra + "}");
  };
  expect_input_error([&] { load_scene(scene_with("a.json", R"("shading": "toon")")); },
                     {"a.json", "shading", "toon", "phong"});
  expect_input_error([&] { load_scene(scene_with("b.json", R"("lights": [{"type": "spot"}])")); },
                     {"b.json", "lights[0].type", "spot"});
  expect_input_error(
      [&] {
        load_scene(
            scene_with("c.json", R"("lights": [{"type": "directional", "direction": [0,0,0]}])"));
      },
      {"c.json", "direction"});
  expect_input_error(
      [&] { load_scene(dir.write("d.json", R"({"meshes": [{"source": "missing.obj"}]})")); },
      {"missing.obj"});
  expect_input_error(
      [&] {
        load_scene(dir.write("e.json", R"({"meshes": [{"source": "tri.obj", "scale": 0}]})"));
      },
      {"e.json", "scale"});
  expect_input_error(
      [&] { load_scene(dir.write("f.json", R"({"meshes": [{"source": "gen:cube"}]})")); },
      {"gen:cube", "unknown generator"});
  dir.write("other.ply", "ply\n");
  expect_input_error(
      [&] { load_scene(dir.write("g.json", R"({"meshes": [{"source": "other.ply"}]})")); },
      {"other.ply", ".obj"});
  expect_input_error(
      [&] {
        load_scene(scene_with("h.json", R"("lights": [{"type": "point", "intensity": -1}])"));
      },
      {"h.json", "lights[0].intensity", "-1"});
  expect_input_error([&] { load_scene(scene_with("i.json", R"("background": [1e300, 0, 0])")); },
                     {"i.json", "background", "1e+300"});
  expect_input_error([&] { load_scene(scene_with("j.json", R"("camera": {"near": 1e-30})")); },
                     {"camera", "1e-30"});
}

TEST(JsonScene, MissingFileIsAnError) {
  expect_input_error([] { load_scene("/nonexistent/scene.json"); },
                     {"/nonexistent/scene.json", "no such file"});
}

TEST(SceneLoader, UnknownKindsAreErrors) {
  TempFolder dir;
  expect_input_error([&] { load_scene(dir.write("a.ply", "ply\n")); },
                     {"a.ply", "unknown scene kind"});
  expect_input_error([&] { load_scene(dir.path("")); }, {"folder"});
}

}  // namespace
}  // namespace rvr

namespace rvr {
namespace {

// A mirroring scale turns the triangles' winding around; the loader turns it back, so the
// front face is still the one its normals point out of.
TEST(JsonScene, MirroringTransformsKeepFrontFacesAndNormalsOutward) {
  TempFolder dir;
  dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n");
  for (const char* scale : {"[-1, 1, 1]", "[1, -2, 1]", "[1, 1, -1]", "-1", "[-1, -1, 1]"}) {
    SCOPED_TRACE(scale);
    const Scene scene = load_scene(dir.write(
        "s.json", std::string(R"({"meshes": [{"source": "tri.obj", "scale": )") + scale + "}]}"));
    const Triangle t = scene.mesh.triangle(0);
    const glm::vec3 face = glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]);
    for (int c = 0; c < 3; ++c) EXPECT_GT(glm::dot(face, t.n[c]), 0.0f) << c;
  }
  // z mirrored: the normal (0, 0, 1) becomes (0, 0, -1), by the inverse transpose
  const Scene flipped = load_scene(
      dir.write("z.json", R"({"meshes": [{"source": "tri.obj", "scale": [1, 1, -1]}]})"));
  EXPECT_EQ(flipped.mesh.triangle(0).n[0], glm::vec3(0, 0, -1));
}

TEST(JsonScene, DuplicateKeysAreErrorsNamingWhere) {
  TempFolder dir;
  dir.write("tri.obj", kTriangleObj);
  expect_input_error(
      [&] {
        load_scene(dir.write("a.json", R"({"meshes": [{"source": "tri.obj"}], "shading": "flat",
                                          "shading": "id"})"));
      },
      {"a.json", "the top-level object", "'shading' is given twice"});
  expect_input_error(
      [&] {
        load_scene(dir.write("b.json", R"({"meshes": [{"source": "tri.obj"},
            {"source": "tri.obj", "scale": 1, "scale": 2}]})"));
      },
      {"b.json", "meshes[1]", "'scale' is given twice"});
  // the same key in two objects is fine
  EXPECT_NO_THROW(load_scene(dir.write(
      "c.json",
      R"({"meshes": [{"source": "tri.obj", "scale": 1}, {"source": "tri.obj", "scale": 2}]})")));
}

TEST(JsonScene, NumberOverflowNamesFileAndLine) {
  TempFolder dir;
  expect_input_error(
      [&] {
        load_scene(dir.write("o.json",
                             "{\"meshes\": [{\"source\": \"gen:sphere\"}],\n"
                             "\"camera\": {\"fov\": 1e999}}"));
      },
      {"o.json:2", "number overflow", "1e999"});
}

TEST(JsonScene, AnEmptySceneMustBeAskedFor) {
  TempFolder dir;
  expect_input_error([&] { load_scene(dir.write("e.json", R"({"meshes": []})")); },
                     {"e.json", "non-empty"});
  const Scene empty = load_scene(dir.write("ok.json", R"({"meshes": [], "allow_empty": true})"));
  EXPECT_EQ(empty.mesh.triangle_count(), 0u);
  expect_input_error(
      [&] { load_scene(dir.write("b.json", R"({"meshes": [], "allow_empty": "yes"})")); },
      {"b.json", "allow_empty", "true or false"});
  // an OBJ without faces is still an error: likely the wrong file
  dir.write("v.obj", "v 0 0 0\n");
  expect_input_error(
      [&] {
        load_scene(
            dir.write("v.json", R"({"meshes": [{"source": "v.obj"}], "allow_empty": true})"));
      },
      {"v.obj", "no faces"});
}

TEST(JsonScene, TheAutomaticCameraBlamesTheSceneNotACamera) {
  TempFolder dir;
  dir.write("same.obj", "v 2 2 2\nv 2 2 2\nv 2 2 2\nf 1 2 3\n");
  expect_input_error(
      [&] { load_scene(dir.write("s.json", R"({"meshes": [{"source": "same.obj"}]})")); },
      {"s.json", "every vertex lies at one point (2, 2, 2)"});
  expect_input_error([&] { load_scene(dir.path("same.obj")); }, {"same.obj", "one point"});
  dir.write("e9.obj", "v 0 0 0\nv 1e9 0 0\nv 0 1 0\nf 1 2 3\n");
  expect_input_error([&] { load_scene(dir.path("e9.obj")); },
                     {"e9.obj", "automatic camera cannot frame", "(0, 0, 0) to (1e+09, 1, 0)"});
  expect_input_error([&] { open_scene_stream(dir.path("e9.obj")); },
                     {"e9.obj", "automatic camera"});
}

}  // namespace
}  // namespace rvr

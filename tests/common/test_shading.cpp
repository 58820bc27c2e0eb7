// SPDX-License-Identifier: Apache-2.0
// One shading function: each mode's defining property, on hand-made hits.
#include <gtest/gtest.h>

#include "common/scene/texture.h"
#include "common/shading/shading.h"

namespace rvr {
namespace {

// A right triangle in z = 0 facing +z, seen from (0.25, 0.25, 2):
//   p2 (0,1)
//   |   `.
//   p0----p1 (1,0)
struct Fixture {
  Scene scene;
  Triangle tri;
  Fixture() {
    scene.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    scene.mesh.normals = {glm::normalize(glm::vec3(-1, 0, 1)), glm::vec3(0, 0, 1),
                          glm::normalize(glm::vec3(0, 1, 1))};
    scene.mesh.uvs = {{0, 0}, {1, 0}, {0, 1}};
    scene.mesh.indices = {{0, 1, 2}};
    scene.mesh.materials = {0};
    scene.camera.eye = {0.25f, 0.25f, 2.0f};
    scene.camera.target = {0.25f, 0.25f, 0.0f};
    tri = scene.mesh.triangle(0);
  }
  ShadingContext context(ShadingMode mode) const {
    return make_shading_context(scene, Camera(scene.camera), mode);
  }
  Hit hit(float b1, float b2) const { return Hit{0, b1, b2, 2.0f}; }
};

TEST(Shading, MissGivesTheBackground) {
  Fixture f;
  f.scene.background = {0.1f, 0.2f, 0.3f};
  EXPECT_EQ(shade(f.context(ShadingMode::Phong), f.tri, Hit{}), glm::vec3(0.1f, 0.2f, 0.3f));
}

TEST(Shading, FlatIsConstantOverTheTriangle) {
  Fixture f;
  const ShadingContext c = f.context(ShadingMode::Flat);
  const glm::vec3 a = shade(c, f.tri, f.hit(0.1f, 0.1f));
  const glm::vec3 b = shade(c, f.tri, f.hit(0.7f, 0.2f));
  // The headlight is directional along forward (-z): the face normal (+z) is lit fully.
  EXPECT_NEAR(a.x, b.x, 1e-6f);
  EXPECT_NEAR(a.x, c.ambient.x * 0.8f + 0.8f, 1e-5f);
}

TEST(Shading, PhongFollowsTheInterpolatedNormal) {
  Fixture f;
  const ShadingContext c = f.context(ShadingMode::Phong);
  // At vertex 1 the normal is +z (fully lit); at vertex 0 it tilts 45 degrees (cos = 0.707).
  EXPECT_NEAR(shade(c, f.tri, f.hit(1.0f, 0.0f)).x, c.ambient.x * 0.8f + 0.8f, 1e-5f);
  EXPECT_NEAR(shade(c, f.tri, f.hit(0.0f, 0.0f)).x, c.ambient.x * 0.8f + 0.8f * 0.70710678f, 1e-5f);
}

TEST(Shading, GouraudInterpolatesVertexColours) {
  Fixture f;
  const ShadingContext c = f.context(ShadingMode::Gouraud);
  const glm::vec3 v0 = shade(c, f.tri, f.hit(0, 0)), v1 = shade(c, f.tri, f.hit(1, 0)),
                  v2 = shade(c, f.tri, f.hit(0, 1));
  const glm::vec3 mid = shade(c, f.tri, f.hit(0.3f, 0.5f));
  const glm::vec3 expected = 0.2f * v0 + 0.3f * v1 + 0.5f * v2;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mid[k], expected[k], 1e-5f);
}

TEST(Shading, NormalViewShowsTheShadingNormal) {
  Fixture f;
  const glm::vec3 n = shade(f.context(ShadingMode::Normal), f.tri, f.hit(1.0f, 0.0f));
  EXPECT_NEAR(n.x, 0.5f, 1e-6f);
  EXPECT_NEAR(n.y, 0.5f, 1e-6f);
  EXPECT_NEAR(n.z, 1.0f, 1e-6f);
}

TEST(Shading, TwoSidedNormalsFaceTheViewer) {
  Fixture f;
  f.scene.camera.eye = {0.25f, 0.25f, -2.0f};  // behind the triangle
  const glm::vec3 n = shade(f.context(ShadingMode::Normal), f.tri, f.hit(1.0f, 0.0f));
  EXPECT_NEAR(n.z, 0.0f, 1e-6f);  // the normal is -z now
  EXPECT_GT(shade(f.context(ShadingMode::Phong), f.tri, f.hit(1.0f, 0.0f)).x, 0.8f);
}

TEST(Shading, DepthViewIsWhiteNearAndDarkFar) {
  Fixture f;
  f.scene.mesh.positions.push_back({0, 0, -10});  // stretch the bounds in depth
  f.scene.mesh.normals.push_back({0, 0, 1});
  f.scene.mesh.uvs.push_back({0, 0});
  const ShadingContext c = f.context(ShadingMode::Depth);
  EXPECT_NEAR(c.depth_lo, 2.0f, 1e-5f);
  EXPECT_NEAR(c.depth_hi, 12.0f, 1e-5f);
  EXPECT_NEAR(shade(c, f.tri, Hit{0, 0, 0, 2.0f}).x, 1.0f, 1e-6f);
  EXPECT_NEAR(shade(c, f.tri, Hit{0, 0, 0, 12.0f}).x, 0.0f, 1e-6f);
  EXPECT_NEAR(shade(c, f.tri, Hit{0, 0, 0, 7.0f}).x, 0.5f, 1e-6f);
}

TEST(Shading, IdViewIsAStableHashOfTheId) {
  Fixture f;
  const ShadingContext c = f.context(ShadingMode::TriangleId);
  EXPECT_EQ(shade(c, f.tri, Hit{42, 0.1f, 0.1f, 2}), id_color(42));
  EXPECT_EQ(shade(c, f.tri, Hit{42, 0.5f, 0.3f, 3}), id_color(42));
  int distinct = 0;
  for (uint32_t id = 0; id < 100; ++id) distinct += id_color(id) != id_color(id + 1);
  EXPECT_EQ(distinct, 100);
}

TEST(Shading, BarycentricViewIsTheWeights) {
  Fixture f;
  EXPECT_EQ(shade(f.context(ShadingMode::Barycentric), f.tri, f.hit(0.25f, 0.5f)),
            glm::vec3(0.25f, 0.25f, 0.5f));
}

TEST(Shading, ShadowedLightsContributeNothing) {
  Fixture f;
  const ShadingContext c = f.context(ShadingMode::Phong);
  const float lit = 1.0f, dark = 0.0f;
  EXPECT_GT(shade(c, f.tri, f.hit(1, 0), &lit).x, 0.5f);
  EXPECT_NEAR(shade(c, f.tri, f.hit(1, 0), &dark).x, c.ambient.x * 0.8f, 1e-6f);
}

TEST(Shading, PointLightsFallOffWithDistanceSquared) {
  Fixture f;
  Light light;
  light.type = Light::Type::Point;
  light.position = {1.0f, 0.0f, 2.0f};  // straight above vertex 1 (normal +z), distance 2
  light.intensity = 4.0f;
  f.scene.lights = {light};
  const ShadingContext c = f.context(ShadingMode::Phong);
  EXPECT_NEAR(shade(c, f.tri, f.hit(1, 0)).x, c.ambient.x * 0.8f + 0.8f * 4.0f / 4.0f, 1e-5f);
}

TEST(Shading, SpecularHighlightFacesTheMirrorDirection) {
  Fixture f;
  f.scene.mesh.normals.assign(3, glm::vec3(0, 0, 1));
  f.tri = f.scene.mesh.triangle(0);
  f.scene.materials[0].ks = glm::vec3(0.5f);
  f.scene.materials[0].ns = 10.0f;
  const ShadingContext c = f.context(ShadingMode::Phong);
  // Below the eye, light, view and normal all point along +z: the full highlight.
  EXPECT_NEAR(shade(c, f.tri, f.hit(0.25f, 0.25f)).x, c.ambient.x * 0.8f + 0.8f + 0.5f, 1e-5f);
  // Off to the side the half vector tilts away and the highlight fades.
  EXPECT_LT(shade(c, f.tri, f.hit(1.0f, 0.0f)).x, c.ambient.x * 0.8f + 0.8f + 0.45f);
}

TEST(Shading, TexturesModulateDiffuseBilinearly) {
  Texture t;
  t.width = 2;
  t.height = 1;
  t.texels = {glm::vec3(0.0f), glm::vec3(1.0f)};
  EXPECT_NEAR(sample_bilinear(t, {0.25f, 0.5f}).x, 0.0f, 1e-6f);  // texel centre 0
  EXPECT_NEAR(sample_bilinear(t, {0.75f, 0.5f}).x, 1.0f, 1e-6f);  // texel centre 1
  EXPECT_NEAR(sample_bilinear(t, {0.5f, 0.5f}).x, 0.5f, 1e-6f);   // between them
  EXPECT_NEAR(sample_bilinear(t, {1.25f, 0.5f}).x, 0.0f, 1e-6f);  // wraps around

  Fixture f;
  f.scene.textures = {t};
  f.scene.materials[0].kd = glm::vec3(1.0f);
  f.scene.materials[0].kd_texture = 0;
  const ShadingContext c = f.context(ShadingMode::Flat);
  // uv = b1 * (1, 0) + b2 * (0, 1): b1 = 0.75 lands on the white texel.
  EXPECT_GT(shade(c, f.tri, f.hit(0.75f, 0.0f)).x, 0.9f);
  EXPECT_LT(shade(c, f.tri, f.hit(0.25f, 0.0f)).x, 0.2f);
}

TEST(Shading, ModeNamesRoundTrip) {
  for (const char* name : {"flat", "gouraud", "phong", "normal", "depth", "id", "barycentric"}) {
    const auto mode = parse_shading_mode(name);
    ASSERT_TRUE(mode) << name;
    EXPECT_EQ(to_string(*mode), name);
  }
  EXPECT_FALSE(parse_shading_mode("toon"));
}

}  // namespace
}  // namespace rvr

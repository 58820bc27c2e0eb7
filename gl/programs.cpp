// SPDX-License-Identifier: Apache-2.0
#include "gl/programs.h"

#include <map>
#include <utility>
#include <vector>

#include "common/util/error.h"

namespace rvr::gl {

namespace {

// Shared by both stages of the draw program: where the triangle's data lives.
const char* const kDrawDeclarations = R"(
layout(binding = 0) uniform usamplerBuffer indices;
layout(binding = 1) uniform samplerBuffer positions;
#if CULLING
layout(binding = 7) uniform usamplerBuffer kept;
#endif
)";

const char* const kVertexMain = R"(
layout(binding = 9) uniform samplerBuffer clip_positions;
out vec3 barycentric;  // one-hot per corner: interpolated, the hit's (b0, b1, b2)
out float view_depth;  // w_clip, the view depth (common/view/camera.h), interpolated
void main() {
  int corner = gl_VertexID % 3;
  int triangle = gl_VertexID / 3;
#if CULLING
  triangle = int(texelFetch(kept, triangle).r);
#endif
  int vertex = int(texelFetch(indices, 3 * triangle + corner).r);
  vec4 clip = texelFetch(clip_positions, vertex);  // computed as raster:tiled computes it
  barycentric = vec3(corner == 0, corner == 1, corner == 2);
  view_depth = clip.w;
  // Our viewport is y-down: negating clip y makes GL's window row 0 our top row.
  gl_Position = vec4(clip.x, -clip.y, clip.z, clip.w);
}
)";

// common/shading/shading.cpp and common/shading/shading_steps.h, step for step, in GLSL: what both
// programs' fragment shaders share (materials, textures, lights, Blinn-Phong).
const char* const kShadingFunctions = R"(
layout(binding = 4) uniform usamplerBuffer triangle_materials;
layout(binding = 5) uniform samplerBuffer materials;
layout(binding = 6) uniform isamplerBuffer texture_table;
layout(binding = 8) uniform samplerBuffer texels;

uniform vec3 eye;
uniform vec3 ambient;
uniform float depth_lo, depth_hi;
uniform int light_is_point[kLights];
uniform vec3 light_position[kLights];
uniform vec3 light_direction[kLights];
uniform vec3 light_color[kLights];
uniform float light_intensity[kLights];

vec3 safe_normalize(vec3 v) {
  float length2 = dot(v, v);
  return length2 > 0.0 ? v * (1.0 / sqrt(length2)) : vec3(0.0, 0.0, 1.0);
}

vec3 id_color(uint triangle) {
  uint h = triangle * 0x9E3779B1u;
  h ^= h >> 16;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  h *= 0xC2B2AE35u;
  h ^= h >> 16;
  return vec3(float(h & 0xFFu), float((h >> 8) & 0xFFu), float((h >> 16) & 0xFFu)) / 255.0;
}

// common/scene/texture.cpp's sample_bilinear: texel centres at half-integers, wrap-around, v = 0
// at the image's bottom row.
vec3 texel_at(ivec4 texture, int x, int y) {
  return texelFetch(texels, texture.x + y * texture.y + x).rgb;
}
int wrap(int i, int n) { return i < 0 ? i + n : (i >= n ? i - n : i); }
vec3 sample_bilinear(int index, vec2 uv) {
  ivec4 t = texelFetch(texture_table, index);  // (first texel, width, height, -)
  if (t.y == 0 || t.z == 0) return vec3(1.0);
  float x = (uv.x - floor(uv.x)) * float(t.y) - 0.5;
  float y = (1.0 - (uv.y - floor(uv.y))) * float(t.z) - 0.5;
  float fx = floor(x), fy = floor(y);
  float ax = x - fx, ay = y - fy;
  int x0 = wrap(int(fx), t.y), x1 = wrap(int(fx) + 1, t.y);
  int y0 = wrap(int(fy), t.z), y1 = wrap(int(fy) + 1, t.z);
  return (1.0 - ay) * ((1.0 - ax) * texel_at(t, x0, y0) + ax * texel_at(t, x1, y0)) +
         ay * ((1.0 - ax) * texel_at(t, x0, y1) + ax * texel_at(t, x1, y1));
}

// Blinn-Phong from every light at one point, n a unit normal facing the viewer.
vec3 light_point(vec3 kd, vec3 ks, float ns, vec3 position, vec3 to_eye, vec3 n) {
  vec3 color = ambient * kd;
  bool specular = ks != vec3(0.0);
  vec3 view = specular ? safe_normalize(to_eye) : vec3(0.0);
  for (int i = 0; i < kLights; ++i) {
    vec3 to_light = -light_direction[i];
    float intensity = light_intensity[i];
    bool valid = true;
    if (light_is_point[i] != 0) {
      vec3 d = light_position[i] - position;
      float d2 = dot(d, d);
      to_light = d * (1.0 / sqrt(d2));
      intensity = light_intensity[i] / d2;
      valid = d2 > 0.0;
    }
    float n_dot_l = dot(n, to_light);
    vec3 contribution = kd * n_dot_l;
    if (specular) {
      float n_dot_h = dot(n, safe_normalize(to_light + view));
      if (n_dot_h > 0.0) contribution += ks * pow(n_dot_h, ns);
    }
    if (valid && n_dot_l > 0.0) color += (intensity * light_color[i]) * contribution;
  }
  return color;
}

)";

// The witness's fragment shader: shade() for the hit GL (or the sample's ray) gives.
const char* const kWitnessFragment = R"(
layout(binding = 2) uniform samplerBuffer normals;
layout(binding = 3) uniform samplerBuffer uvs;
in vec3 barycentric;
in float view_depth;
#if SAMPLE_RAYS
uniform vec2 viewport_size;  // width, height
uniform vec3 ray_forward, ray_right, ray_up;  // Camera: direction = forward + sx right + sy up
#endif
// GL's depth test compares the view depth itself, scaled by a power of two (exactly): the
// float raster:tiled compares. GL's own window depth, z_w = f / (f - n) * (1 - n / d), has
// steps d / n times coarser in relative view depth, and would tie where raster does not.
uniform float depth_scale;
layout(location = 0) out vec4 out_color;
layout(location = 1) out uint out_triangle;
layout(location = 2) out float out_depth;

vec3 shade(uint triangle, float b0, float b1, float b2, float depth) {
#if MODE == MODE_ID
  return id_color(triangle);
#elif MODE == MODE_BARYCENTRIC
  return vec3(b0, b1, b2);
#elif MODE == MODE_DEPTH
  float g = 1.0 - (depth - depth_lo) / (depth_hi - depth_lo);
  return vec3(clamp(g, 0.0, 1.0));
#else
  int v[3];
  vec3 p[3], n[3];
  vec2 uv[3];
  for (int k = 0; k < 3; ++k) {
    v[k] = int(texelFetch(indices, 3 * int(triangle) + k).r);
    p[k] = texelFetch(positions, v[k]).xyz;
    n[k] = texelFetch(normals, v[k]).xyz;
    uv[k] = texelFetch(uvs, HAS_UVS ? v[k] : 0).xy;
  }
  int m = int(texelFetch(triangle_materials, int(triangle)).r);
  vec4 m0 = texelFetch(materials, 2 * m), m1 = texelFetch(materials, 2 * m + 1);
  vec3 ks = m1.rgb;
  float ns = m0.a;
  int texture = int(m1.a);
  vec3 position = b0 * p[0] + b1 * p[1] + b2 * p[2];
  vec3 to_eye = eye - position;
  vec3 face = cross(p[1] - p[0], p[2] - p[0]);
  // Two-sided: the side the viewer sees decides which way every normal faces.
  float side = dot(face, to_eye) < 0.0 ? -1.0 : 1.0;
  vec3 interpolated = b0 * n[0] + b1 * n[1] + b2 * n[2];
#if MODE == MODE_NORMAL
  return 0.5 * (side * safe_normalize(interpolated) + 1.0);
#elif MODE == MODE_GOURAUD
  vec3 color = vec3(0.0);
  float w[3] = float[3](b0, b1, b2);
  for (int k = 0; k < 3; ++k) {
    vec3 kd_k = m0.rgb;
    if (texture >= 0) kd_k *= sample_bilinear(texture, uv[k]);
    color += w[k] * light_point(kd_k, ks, ns, p[k], eye - p[k], side * n[k]);
  }
  return color;
#else
  vec3 kd = m0.rgb;
  if (texture >= 0) kd *= sample_bilinear(texture, b0 * uv[0] + b1 * uv[1] + b2 * uv[2]);
#if MODE == MODE_FLAT
  return light_point(kd, ks, ns, position, to_eye, side * safe_normalize(face));
#else
  return light_point(kd, ks, ns, position, to_eye, side * safe_normalize(interpolated));
#endif
#endif
#endif
}

#if SAMPLE_RAYS
// The hit at this sample: the ray through it (Camera::ray_through's terms) meets the
// triangle's plane (Moeller-Trumbore), giving b1, b2 and the view depth (dot(direction,
// forward) = 1). In double: in float, the cross products of a small triangle far from the eye
// cancel, and a surface seen nearly edge-on (det near 0) turns that into barycentrics off by
// a hundredth (gen:plane seen 0.06 degrees off its plane at 128x96: 69/255 in sRGB).
void sample_hit(uint triangle, out float b1, out float b2, out float depth) {
  dvec3 p[3];
  for (int k = 0; k < 3; ++k)
    p[k] = dvec3(texelFetch(positions, int(texelFetch(indices, 3 * int(triangle) + k).r)).xyz);
  dvec2 raster = dvec2(floor(gl_FragCoord.xy) + gl_SamplePosition);  // row 0 is our top row
  double sx = 2.0LF * raster.x / double(viewport_size.x) - 1.0LF;
  double sy = 1.0LF - 2.0LF * raster.y / double(viewport_size.y);
  dvec3 d = dvec3(ray_forward) + sx * dvec3(ray_right) + sy * dvec3(ray_up);
  dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
  dvec3 pv = cross(d, e2), tv = dvec3(eye) - p[0], qv = cross(tv, e1);
  double inv_det = 1.0LF / dot(e1, pv);
  b1 = float(dot(tv, pv) * inv_det);
  b2 = float(dot(d, qv) * inv_det);
  depth = float(dot(e2, qv) * inv_det);
}
#endif

void main() {
  uint triangle = uint(gl_PrimitiveID);
#if CULLING
  triangle = texelFetch(kept, gl_PrimitiveID).r;
#endif
  float b1, b2, depth;
#if SAMPLE_RAYS
  sample_hit(triangle, b1, b2, depth);
#else
  b1 = barycentric.y;
  b2 = barycentric.z;
  depth = view_depth;
#endif
  // b0 as shade() computes it, from b1 and b2.
  out_color = vec4(shade(triangle, 1.0 - b1 - b2, b1, b2, depth), 1.0);
  out_triangle = triangle;
  out_depth = depth;
  gl_FragDepth = depth * depth_scale;
}
)";

// The application program: vertex arrays and indexed drawing, the vertex stage transforming
// each vertex once and GL interpolating position, normal and uv; Phong from those, the
// material by gl_PrimitiveID; colour only.
const char* const kApplicationVertex = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;  // (0, 0) when the mesh has none: the attribute is off
uniform mat4 clip_from_world;
out vec3 world_position;
out vec3 world_normal;
out vec2 texture_uv;
void main() {
  vec4 clip = clip_from_world * vec4(position, 1.0);
  world_position = position;
  world_normal = normal;
  texture_uv = uv;
  gl_Position = vec4(clip.x, -clip.y, clip.z, clip.w);  // y-down, as the witness's
}
)";

const char* const kApplicationFragment = R"(
in vec3 world_position;
in vec3 world_normal;
in vec2 texture_uv;
layout(location = 0) out vec4 out_color;
void main() {
  int m = int(texelFetch(triangle_materials, gl_PrimitiveID).r);
  vec4 m0 = texelFetch(materials, 2 * m), m1 = texelFetch(materials, 2 * m + 1);
  vec3 kd = m0.rgb;
  int texture = int(m1.a);
  if (texture >= 0) kd *= sample_bilinear(texture, texture_uv);
  // Two-sided as shade(): GL's front face is the one whose corners run counter-clockwise
  // seen from the eye (glFrontFace(GL_CW) undoes the y flip).
  float side = gl_FrontFacing ? 1.0 : -1.0;
  vec3 color = light_point(kd, m1.rgb, m0.a, world_position, eye - world_position,
                           side * safe_normalize(world_normal));
  out_color = vec4(color, 1.0);
}
)";

std::string header(ShadingMode mode, size_t light_count, bool culling, bool has_uvs,
                   bool sample_rays) {
  std::string h = "#version 450 core\n";
  h += "#define MODE_FLAT " + std::to_string(int(ShadingMode::Flat)) + "\n";
  h += "#define MODE_GOURAUD " + std::to_string(int(ShadingMode::Gouraud)) + "\n";
  h += "#define MODE_PHONG " + std::to_string(int(ShadingMode::Phong)) + "\n";
  h += "#define MODE_NORMAL " + std::to_string(int(ShadingMode::Normal)) + "\n";
  h += "#define MODE_DEPTH " + std::to_string(int(ShadingMode::Depth)) + "\n";
  h += "#define MODE_ID " + std::to_string(int(ShadingMode::TriangleId)) + "\n";
  h += "#define MODE_BARYCENTRIC " + std::to_string(int(ShadingMode::Barycentric)) + "\n";
  h += "#define MODE " + std::to_string(int(mode)) + "\n";
  h += std::string("#define CULLING ") + (culling ? "1" : "0") + "\n";
  h += std::string("#define HAS_UVS ") + (has_uvs ? "true" : "false") + "\n";
  h += std::string("#define SAMPLE_RAYS ") + (sample_rays ? "1" : "0") + "\n";
  h += "const int kLights = " + std::to_string(light_count) + ";\n";
  return h;
}

// Unless GL says `status` for the shader or program, throws with GL's log after deleting it.
// The GL functions for shaders and for programs, passed in: one check serves both.
using GetStatus = void (*)(GLuint, GLenum, GLint*);
using GetLog = void (*)(GLuint, GLsizei, GLsizei*, GLchar*);
using Delete = void (*)(GLuint);
void expect_status(GLuint object, GLenum status, GetStatus get_status, GetLog get_log,
                   Delete destroy, const char* failure) {
  GLint ok = 0;
  get_status(object, status, &ok);
  if (ok) return;
  std::vector<char> log(8192);
  get_log(object, GLsizei(log.size()), nullptr, log.data());
  destroy(object);
  throw_input_error(std::string("gl:llvmpipe: ") + failure + ": " + log.data());
}

GLuint compile(GLenum type, const std::string& source) {
  const GLuint shader = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  expect_status(shader, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, glDeleteShader,
                "a shader does not compile");
  return shader;
}

}  // namespace

ProgramSources draw_program_sources(ShadingMode mode, size_t light_count, bool culling,
                                    bool has_uvs, bool sample_rays) {
  const std::string h = header(mode, light_count, culling, has_uvs, sample_rays);
  return {h + kDrawDeclarations + kVertexMain,
          h + kDrawDeclarations + kShadingFunctions + kWitnessFragment};
}

ProgramSources application_program_sources(size_t light_count, bool has_uvs) {
  const std::string h = header(ShadingMode::Phong, light_count, false, has_uvs, false);
  return {h + kApplicationVertex, h + kShadingFunctions + kApplicationFragment};
}

void set_shading_uniforms(GLuint p, const ShadingContext& shading) {
  auto at = [p](const char* name) { return glGetUniformLocation(p, name); };
  glProgramUniform3fv(p, at("eye"), 1, &shading.eye[0]);
  glProgramUniform3fv(p, at("ambient"), 1, &shading.ambient[0]);
  glProgramUniform1f(p, at("depth_lo"), shading.depth_lo);
  glProgramUniform1f(p, at("depth_hi"), shading.depth_hi);
  std::vector<GLint> is_point;
  std::vector<glm::vec3> position, direction, color;
  std::vector<float> intensity;
  for (const Light& light : shading.lights) {
    is_point.push_back(light.type == Light::Type::Point ? 1 : 0);
    position.push_back(light.position);
    direction.push_back(light.direction);
    color.push_back(light.color);
    intensity.push_back(light.intensity);
  }
  const GLsizei n = GLsizei(shading.lights.size());
  glProgramUniform1iv(p, at("light_is_point"), n, is_point.data());
  glProgramUniform3fv(p, at("light_position"), n, &position[0][0]);
  glProgramUniform3fv(p, at("light_direction"), n, &direction[0][0]);
  glProgramUniform3fv(p, at("light_color"), n, &color[0][0]);
  glProgramUniform1fv(p, at("light_intensity"), n, intensity.data());
}

ProgramSources resolve_program_sources() {
  return {R"(#version 450 core
void main() {  // one triangle over the whole target
  vec2 corner = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(corner, 0.0, 1.0);
}
)",
          R"(#version 450 core
layout(binding = 0) uniform sampler2DMS colors;
layout(binding = 1) uniform usampler2DMS triangles;
layout(binding = 2) uniform sampler2DMS depths;
uniform int spp;
layout(location = 0) out vec4 out_color;
layout(location = 1) out uint out_triangle;
layout(location = 2) out float out_depth;
void main() {  // texel (x * spp + s, y) <- sample s of pixel (x, y)
  ivec2 texel = ivec2(gl_FragCoord.xy);
  ivec2 pixel = ivec2(texel.x / spp, texel.y);
  int s = texel.x - pixel.x * spp;
  out_color = texelFetch(colors, pixel, s);
  out_triangle = texelFetch(triangles, pixel, s).r;
  out_depth = texelFetch(depths, pixel, s).r;
}
)"};
}

GLuint link_program(const ProgramSources& sources) {
  const GLuint vertex = compile(GL_VERTEX_SHADER, sources.vertex);
  const GLuint fragment = compile(GL_FRAGMENT_SHADER, sources.fragment);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glLinkProgram(program);
  glDeleteShader(vertex);  // flagged; freed with the program
  glDeleteShader(fragment);
  expect_status(program, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, glDeleteProgram,
                "the program does not link");
  return program;
}

GLuint cached_program(const ProgramSources& sources) {
  static std::map<std::pair<std::string, std::string>, GLuint> programs;  // under ContextLock
  const auto key = std::make_pair(sources.vertex, sources.fragment);
  auto it = programs.find(key);
  if (it == programs.end()) it = programs.emplace(key, link_program(sources)).first;
  return it->second;
}

}  // namespace rvr::gl

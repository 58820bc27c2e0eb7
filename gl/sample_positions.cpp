// SPDX-License-Identifier: Apache-2.0
#include "gl/sample_positions.h"

#include <cstdio>

#include "common/view/samples.h"
#include "gl/gl_api.h"
#include "gl/gl_objects.h"

namespace rvr::gl {

std::vector<glm::vec2> query_sample_positions(int samples) {
  std::vector<glm::vec2> positions;
  {
    const GlTexture texture = GlTexture::make();
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, texture.get());
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_RGBA8, 1, 1, GL_TRUE);
    const GlFramebuffer framebuffer = GlFramebuffer::make();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE,
                           texture.get(), 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE) {
      GLint count = 0;
      glGetIntegerv(GL_SAMPLES, &count);
      for (GLint i = 0; i < count; ++i) {
        float p[2] = {0.0f, 0.0f};
        glGetMultisamplefv(GL_SAMPLE_POSITION, GLuint(i), p);
        positions.emplace_back(p[0], p[1]);
      }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }              // the framebuffer and the texture deleted, in that order
  glGetError();  // an incomplete framebuffer is an answer here, not an error to keep
  return positions;
}

std::string sample_pattern_mismatch(int spp) {
  if (spp == 1) return "";
  if (!is_supported_spp(spp)) return "rvr has no " + std::to_string(spp) + "-sample pattern";
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (spp > max_samples)
    return "llvmpipe draws at most " + std::to_string(max_samples) + " samples per pixel";
  const std::vector<glm::vec2> gl_positions = query_sample_positions(spp);
  if (int(gl_positions.size()) != spp)
    return "llvmpipe gives " + std::to_string(gl_positions.size()) + " samples when asked for " +
           std::to_string(spp);
  const auto ours = sample_pattern_sixteenths(spp);
  for (int s = 0; s < spp; ++s) {
    const glm::vec2 expected = glm::vec2(ours[size_t(s)]) / 16.0f;  // exact: multiples of 1/16
    if (gl_positions[size_t(s)] != expected) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "llvmpipe's sample %d sits at (%g, %g) of the pixel, rvr's at (%g, %g)", s,
                    gl_positions[size_t(s)].x, gl_positions[size_t(s)].y, expected.x, expected.y);
      return text;
    }
  }
  return "";
}

}  // namespace rvr::gl

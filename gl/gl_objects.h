// SPDX-License-Identifier: Apache-2.0
#pragma once
// GL object names held as values: a handle owns one object, made by make() (glGen*) and
// deleted (glDelete*) when the handle goes, so that a frame whose construction throws halfway
// frees what it had made and a frame's destructor has nothing to list. Needs the context
// that made the object current when the handle goes, as every GL call does.
#include <utility>

#include "gl/gl_api.h"

namespace rvr::gl {

template <auto Generate, auto Delete>
class GlObject {
 public:
  GlObject() = default;  // no object
  static GlObject make() {
    GlObject object;
    Generate(1, &object.name_);
    return object;
  }
  ~GlObject() {
    if (name_ != 0) Delete(1, &name_);
  }
  GlObject(GlObject&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    std::swap(name_, other.name_);
    return *this;
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;

  GLuint get() const { return name_; }  // 0 for none

 private:
  GLuint name_ = 0;
};

using GlBuffer = GlObject<glGenBuffers, glDeleteBuffers>;
using GlTexture = GlObject<glGenTextures, glDeleteTextures>;
using GlFramebuffer = GlObject<glGenFramebuffers, glDeleteFramebuffers>;
using GlRenderbuffer = GlObject<glGenRenderbuffers, glDeleteRenderbuffers>;
using GlVertexArray = GlObject<glGenVertexArrays, glDeleteVertexArrays>;
using GlQuery = GlObject<glGenQueries, glDeleteQueries>;

}  // namespace rvr::gl

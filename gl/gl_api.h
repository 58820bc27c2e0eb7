// SPDX-License-Identifier: Apache-2.0
#pragma once
// OpenGL 4.5 core entry points, as Mesa's OSMesa exports them (libOSMesa carries the whole GL
// API, so no loader is needed).
#define GL_GLEXT_PROTOTYPES 1  // before GL/gl.h, which GL/osmesa.h includes
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

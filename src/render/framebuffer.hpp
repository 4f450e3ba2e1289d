// Internal: an offscreen framebuffer (colour and depth renderbuffers,
// multisampled or not) and reading one back into an Image (framebuffer.cpp).
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include "palpebra/error.hpp"
#include "palpebra/render/image.hpp"

namespace palpebra::render {

struct Framebuffer {
  GLuint fbo = 0, colour = 0, depth = 0;
  void destroy();
  // (Re)creates it at w x h with `samples` (1: not multisampled) and the colour `format`.
  Result<void> create(int w, int h, int samples, GLenum format);
};

// The colour attachment of `fbo` as an Image of `channels` (top row first).
Image read_back(GLuint fbo, int w, int h, GLenum format, int channels);

}  // namespace palpebra::render

// An offscreen framebuffer and its read-back (framebuffer.hpp).
#include "framebuffer.hpp"

#include <cstring>
#include <string>
#include <vector>

namespace palpebra::render {

void Framebuffer::destroy() {
  if (fbo) glDeleteFramebuffers(1, &fbo);
  if (colour) glDeleteRenderbuffers(1, &colour);
  if (depth) glDeleteRenderbuffers(1, &depth);
  fbo = colour = depth = 0;
}

Result<void> Framebuffer::create(int w, int h, int samples, GLenum format) {
  destroy();
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &colour);
  glBindRenderbuffer(GL_RENDERBUFFER, colour);
  if (samples > 1) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
  else glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  if (samples > 1) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
  else glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    return Error{"renderer: offscreen framebuffer " + std::to_string(w) + "x" + std::to_string(h) + " with " +
                 std::to_string(samples) + " samples is incomplete (status 0x" + std::to_string(status) + ")"};
  return {};
}

Image read_back(GLuint fbo, int w, int h, GLenum format, int channels) {
  Image img(w, h, channels);
  std::vector<uint8_t> raw(size_t(w) * h * channels);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, format, GL_UNSIGNED_BYTE, raw.data());
  const size_t row = size_t(w) * channels;
  for (int y = 0; y < h; ++y) std::memcpy(&img.pixels[size_t(y) * row], &raw[size_t(h - 1 - y) * row], row);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return img;
}

}  // namespace palpebra::render

// Compiling and linking the renderer's GLSL programs (gl_program.hpp).
#include "gl_program.hpp"

#include <string>

namespace palpebra::render {
namespace {

Result<GLuint> compile(GLenum type, const char* source, const char* name) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    return Error{std::string("renderer: shader '") + name + "' does not compile: " + log};
  }
  return s;
}

}  // namespace

Result<GLuint> link_program(const char* vs, const char* fs, const char* name) {
  auto v = compile(GL_VERTEX_SHADER, vs, name);
  if (!v) return v.error();
  auto f = compile(GL_FRAGMENT_SHADER, fs, name);
  if (!f) return f.error();
  GLuint p = glCreateProgram();
  glAttachShader(p, *v);
  glAttachShader(p, *f);
  glLinkProgram(p);
  glDeleteShader(*v);
  glDeleteShader(*f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    glDeleteProgram(p);
    return Error{std::string("renderer: program '") + name + "' does not link: " + log};
  }
  return p;
}

}  // namespace palpebra::render

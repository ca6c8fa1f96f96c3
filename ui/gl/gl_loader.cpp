#include "ui/gl/gl_loader.hpp"

#include <stdexcept>

#include "ui/gl/gl.hpp"

namespace es::ui {
namespace {
std::string gl_string(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}
}  // namespace

GlInfo current_gl_info() {
  GlInfo info;
  info.vendor = gl_string(GL_VENDOR);
  info.renderer = gl_string(GL_RENDERER);
  info.version = gl_string(GL_VERSION);
  info.glsl = gl_string(GL_SHADING_LANGUAGE_VERSION);
  glGetIntegerv(GL_MAJOR_VERSION, &info.major);
  glGetIntegerv(GL_MINOR_VERSION, &info.minor);
  return info;
}

GlInfo load_gl(GlProcLoader loader) {
  // glad's loader type takes the same signature; the cast only renames the pointer type.
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(loader));
  if (version == 0) throw std::runtime_error("could not load OpenGL functions (no current context?)");
  GlInfo info = current_gl_info();
  if (info.renderer.empty()) throw std::runtime_error("glGetString returned NULL: is libGL linked next to OSMesa?");
  if (info.major * 10 + info.minor < 33) {
    throw std::runtime_error("OpenGL 3.3 core needed, context has " + info.version);
  }
  return info;
}

void check_gl(const char* what) {
  GLenum first = GL_NO_ERROR;
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
    if (first == GL_NO_ERROR) first = e;
  }
  if (first != GL_NO_ERROR) {
    throw std::runtime_error(std::string("OpenGL error 0x") + std::to_string(first) + " in " + what);
  }
}

}  // namespace es::ui

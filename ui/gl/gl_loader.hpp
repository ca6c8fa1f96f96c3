#pragma once
// Loads glad's function pointers from whichever context is current (OSMesa, GLFW, EGL). Call it
// once after making the first context current; every later context must be compatible.
#include <string>

namespace es::ui {

using GlProc = void (*)();
using GlProcLoader = GlProc (*)(const char* name);

struct GlInfo {
  std::string vendor, renderer, version, glsl;
  int major = 0, minor = 0;
};

// Throws std::runtime_error if the loader fails or the context is older than 3.3.
GlInfo load_gl(GlProcLoader loader);
// Reads the strings of the current context.
GlInfo current_gl_info();
// Throws std::runtime_error naming `what` if glGetError reports an error (drains the queue).
void check_gl(const char* what);

}  // namespace es::ui

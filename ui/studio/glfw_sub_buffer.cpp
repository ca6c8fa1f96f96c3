#include "ui/studio/glfw_sub_buffer.hpp"

#include <string_view>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "ui/gl/gl.hpp"
#include "ui/studio/copy_rects.hpp"

namespace es::studio {

std::optional<SubBufferPresenter> SubBufferPresenter::for_window(GLFWwindow* window) {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const std::string_view r = renderer ? renderer : "";
  if (r.find("llvmpipe") == r.npos && r.find("softpipe") == r.npos) return std::nullopt;
  if (!glfwExtensionSupported("GLX_MESA_copy_sub_buffer")) return std::nullopt;  // none under EGL
  // GLX entry points through GLFW's loader (glXGetProcAddress), so that no GLX header meets
  // glad's GL one: the current display and drawable are the window's.
  using GetDisplay = void* (*)();
  using GetDrawable = unsigned long (*)();
  const auto display = reinterpret_cast<GetDisplay>(glfwGetProcAddress("glXGetCurrentDisplay"));
  const auto drawable = reinterpret_cast<GetDrawable>(glfwGetProcAddress("glXGetCurrentDrawable"));
  SubBufferPresenter p;
  p.window_ = window;
  p.copy_ = reinterpret_cast<CopySubBuffer>(glfwGetProcAddress("glXCopySubBufferMESA"));
  if (!display || !drawable || !p.copy_) return std::nullopt;
  p.display_ = display();
  p.drawable_ = drawable();
  if (!p.display_ || !p.drawable_) return std::nullopt;
  return p;
}

bool SubBufferPresenter::follow_size(int width, int height) {
  if (width <= 0 || height <= 0 || (width == width_ && height == height_)) return false;
  if (width_) glfwSwapBuffers(window_);
  width_ = width;
  height_ = height;
  return true;
}

void SubBufferPresenter::copy(const std::vector<PixelRect>& rects, int height) const {
  // GLX counts rows from the bottom. Each copy flushes the context and waits for its pixels,
  // then waits for the server (copy_rects.hpp): neighbours share one.
  for (const PixelRect& r : rects_to_copy(rects))
    copy_(display_, drawable_, r.x0, height - r.y1, r.x1 - r.x0, r.y1 - r.y0);
}

}  // namespace es::studio

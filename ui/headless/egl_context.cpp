#include "ui/headless/egl_context.hpp"

// EGL/egl.h only declares types and constants here; every function comes from dlsym, and GL
// functions reach glad through eglGetProcAddress (EGL 1.5 returns core GL entry points too).
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <stdexcept>
#include <string>
#include <utility>

#include "ui/gl/gl.hpp"

namespace es::ui {
namespace {

// The EGL entry points this backend uses, from one dlopen'ed libEGL.so.1 (glvnd's or Mesa's).
struct EglApi {
  void* library = nullptr;
  PFNEGLGETPROCADDRESSPROC GetProcAddress = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplayEXT = nullptr;
  PFNEGLINITIALIZEPROC Initialize = nullptr;
  PFNEGLTERMINATEPROC Terminate = nullptr;
  PFNEGLBINDAPIPROC BindAPI = nullptr;
  PFNEGLCREATECONTEXTPROC CreateContext = nullptr;
  PFNEGLDESTROYCONTEXTPROC DestroyContext = nullptr;
  PFNEGLMAKECURRENTPROC MakeCurrent = nullptr;
  PFNEGLQUERYSTRINGPROC QueryString = nullptr;
  PFNEGLGETERRORPROC GetError = nullptr;

  EglApi() {
    library = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!library) throw std::runtime_error(std::string("EGL backend: cannot load libEGL.so.1: ") + dlerror());
    auto get = [&](auto& f, const char* name) {
      f = reinterpret_cast<std::remove_reference_t<decltype(f)>>(dlsym(library, name));
      if (!f) throw std::runtime_error(std::string("EGL backend: libEGL.so.1 has no ") + name);
    };
    get(GetProcAddress, "eglGetProcAddress");
    get(Initialize, "eglInitialize");
    get(Terminate, "eglTerminate");
    get(BindAPI, "eglBindAPI");
    get(CreateContext, "eglCreateContext");
    get(DestroyContext, "eglDestroyContext");
    get(MakeCurrent, "eglMakeCurrent");
    get(QueryString, "eglQueryString");
    get(GetError, "eglGetError");
    GetPlatformDisplayEXT =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(GetProcAddress("eglGetPlatformDisplayEXT"));
    if (!GetPlatformDisplayEXT) throw std::runtime_error("EGL backend: no eglGetPlatformDisplayEXT");
  }
  ~EglApi() {
    if (library) dlclose(library);
  }
  EglApi(const EglApi&) = delete;
  EglApi& operator=(const EglApi&) = delete;
};

// Entry points of every kind the pictures use (clears, buffers, textures, framebuffers, shaders,
// vertex arrays, read-back): if EGL hands out the ones glad already holds for these, it hands
// out GLVND's dispatch stubs, which call whichever context is current on the calling thread.
bool egl_gives_the_loaded_entry_points(PFNEGLGETPROCADDRESSPROC get) {
  const std::pair<const char*, void*> loaded[] = {
      {"glClear", reinterpret_cast<void*>(glad_glClear)},
      {"glDrawArrays", reinterpret_cast<void*>(glad_glDrawArrays)},
      {"glBufferData", reinterpret_cast<void*>(glad_glBufferData)},
      {"glTexImage2D", reinterpret_cast<void*>(glad_glTexImage2D)},
      {"glBindFramebuffer", reinterpret_cast<void*>(glad_glBindFramebuffer)},
      {"glUseProgram", reinterpret_cast<void*>(glad_glUseProgram)},
      {"glGenVertexArrays", reinterpret_cast<void*>(glad_glGenVertexArrays)},
      {"glReadPixels", reinterpret_cast<void*>(glad_glReadPixels)},
  };
  for (const auto& [name, pointer] : loaded) {
    if (!pointer || reinterpret_cast<void*>(get(name)) != pointer) return false;
  }
  return true;
}

class EglContext final : public HeadlessContext {
 public:
  // load_gl_functions: load glad from this context (the first context of the process); otherwise glad
  // stays as loaded, and the context is refused unless EGL gives the same entry points.
  explicit EglContext(bool load_gl_functions) : owns_display_(load_gl_functions) {
    try {
      open(load_gl_functions);
    } catch (...) {
      close();  // a context refused must not stay current: the caller may fall back to another API's
      throw;
    }
  }
  ~EglContext() override { close(); }

  std::string backend() const override { return "egl"; }
  void make_current() override {
    if (!egl_.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw std::runtime_error("EGL backend: eglMakeCurrent failed, error " + hex(egl_.GetError()));
    }
  }
  const GlInfo& info() const override { return info_; }

 private:
  void open(bool load_gl_functions) {
    display_ = egl_.GetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (display_ == EGL_NO_DISPLAY || !egl_.Initialize(display_, &major, &minor)) {
      throw std::runtime_error("EGL backend: no surfaceless display (EGL_MESA_platform_surfaceless), error " +
                               hex(egl_.GetError()));
    }
    initialised_ = true;
    const char* extensions = egl_.QueryString(display_, EGL_EXTENSIONS);
    const std::string ext = extensions ? extensions : "";
    // Everything is drawn into framebuffer objects: no surface, and so no config either.
    for (const char* needed : {"EGL_KHR_surfaceless_context", "EGL_KHR_no_config_context"}) {
      if (ext.find(needed) == std::string::npos) throw std::runtime_error(std::string("EGL backend: no ") + needed);
    }
    if (!egl_.BindAPI(EGL_OPENGL_API)) throw std::runtime_error("EGL backend: eglBindAPI(EGL_OPENGL_API) failed");
    const EGLint attribs[] = {
        EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = egl_.CreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (context_ == EGL_NO_CONTEXT) {
      throw std::runtime_error("EGL backend: no OpenGL 3.3 core context, error " + hex(egl_.GetError()));
    }
    make_current();
    if (load_gl_functions) {
      // eglGetProcAddress has glad's loader signature (a name in, a function pointer out).
      info_ = load_gl(reinterpret_cast<GlProcLoader>(egl_.GetProcAddress));
    } else if (!egl_gives_the_loaded_entry_points(egl_.GetProcAddress)) {
      throw std::runtime_error("EGL backend: its GL entry points are not the ones already loaded (no GLVND?)");
    } else {
      info_ = current_gl_info();
    }
  }
  void close() {
    if (context_ != EGL_NO_CONTEXT) {
      egl_.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      egl_.DestroyContext(display_, context_);
      context_ = EGL_NO_CONTEXT;
    }
    // One surfaceless display per process, whoever initialised it: eglTerminate would end it for
    // every context on it, so the context for loaded functions (a second one) leaves it be.
    if (initialised_ && owns_display_) egl_.Terminate(display_);
    initialised_ = false;
  }
  static std::string hex(EGLint e) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04x", static_cast<unsigned>(e));
    return buf;
  }

  EglApi egl_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  bool initialised_ = false;
  bool owns_display_ = true;
  EGLContext context_ = EGL_NO_CONTEXT;
  GlInfo info_;
};

}  // namespace

std::unique_ptr<HeadlessContext> make_egl_context() {
  return std::make_unique<EglContext>(true);
}

std::unique_ptr<HeadlessContext> make_egl_context_for_loaded_gl() {
  return std::make_unique<EglContext>(false);
}

}  // namespace es::ui

#include "ui/studio/glfw_window.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

// glad is the only GL header: GLFW must not pull in the system's GL/gl.h.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "ui/export/png.hpp"
#include "ui/gl/gl.hpp"
#include "ui/gl/gl_loader.hpp"
#include "ui/headless/egl_context.hpp"
#include "ui/studio/app_state.hpp"
#include "ui/studio/config_dir.hpp"
#include "ui/studio/font_sampling.hpp"
#include "ui/studio/frame_pacer.hpp"
#include "ui/studio/frame_stats.hpp"
#include "ui/studio/glfw_sub_buffer.hpp"
#include "ui/studio/learner_set.hpp"
#include "ui/studio/retained_frame.hpp"

namespace es::studio {

namespace {

// What the window's callbacks reach (its user pointer).
struct WindowHooks {
  App* app;
  bool exposed = true;  // the window system lost the window's pixels: present the kept frame
};

void refresh_callback(GLFWwindow* window) {
  if (auto* hooks = static_cast<WindowHooks*>(glfwGetWindowUserPointer(window))) hooks->exposed = true;
}

// Keys that are the window's business rather than a widget's: F12 screenshot, Ctrl+Q quit.
// Installed before ImGui's backend, which chains to it after updating ImGui's own state.
void key_callback(GLFWwindow* window, int key, int, int action, int mods) {
  auto* hooks = static_cast<WindowHooks*>(glfwGetWindowUserPointer(window));
  App* app = hooks ? hooks->app : nullptr;
  if (!app || action != GLFW_PRESS) return;
  if (key == GLFW_KEY_F12) app->request_window_screenshot();
  if (key == GLFW_KEY_Q && (mods & GLFW_MOD_CONTROL)) app->request_quit();
}

void glfw_error(int code, const char* text) {
  std::cerr << "GLFW error " << code << ": " << text << "\n";
}

// The back buffer as an image, top row first.
ui::Image read_back_buffer(int w, int h) {
  ui::Image img;
  img.width = w;
  img.height = h;
  img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  std::vector<std::uint8_t> rows(img.rgba.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  const std::size_t stride = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h; ++y) {
    std::copy_n(rows.data() + static_cast<std::size_t>(h - 1 - y) * stride, stride, img.rgba.data() + y * stride);
  }
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;  // the window is opaque
  return img;
}

// The picture thread's context: an EGL surfaceless one, made on that thread. Its display is an
// llvmpipe screen of its own, so its pictures rasterise on rasteriser threads of their own, at
// the picture thread's priority (nice 15). A hidden window's context would share the window's
// screen, whose one pair of rasteriser threads (Mesa 22.3) takes the scenes of both contexts in
// turn: a frame's swap then waited behind a picture being rasterised. The GL entry points glad
// loaded from GLFW dispatch to whichever context is current on the calling thread (GLVND);
// make_egl_context_for_loaded_gl checks that EGL gives the same ones.
class SurfacelessContext : public PictureContext {
 public:
  explicit SurfacelessContext(std::unique_ptr<ui::HeadlessContext> context) : context_(std::move(context)) {}

 private:
  std::unique_ptr<ui::HeadlessContext> context_;
};

// Where EGL is missing or refused: a hidden window's context, made current on the picture
// thread (GLFW creates windows on the main thread only; a context may be made current on any).
class HiddenWindowContext : public PictureContext {
 public:
  explicit HiddenWindowContext(GLFWwindow* window) { glfwMakeContextCurrent(window); }
  ~HiddenWindowContext() override { glfwMakeContextCurrent(nullptr); }
};

// Iterations per second of the active learner over the measured frames (the benchmark compares
// it with the same learner headless).
class LearnerRate {
 public:
  void start(App& app) {
    t0_ = std::chrono::steady_clock::now();
    iteration0_ = app.learners().active_snapshot()->iteration;
  }
  std::string report(App& app) const {
    const auto s = app.learners().active_snapshot();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const int done = s->iteration - iteration0_;
    char buf[200];
    std::snprintf(buf, sizeof buf, "learner: %d iterations (%d to %d) in %.2f s = %.2f per second, %d threads", done,
                  iteration0_, s->iteration, seconds, seconds > 0 ? done / seconds : 0.0, s->config.threads);
    const auto& pictures = app.state().pictures;
    return std::string(buf) + "\npictures: " + std::to_string(pictures ? pictures->drawn() : 0) +
           " drawn on the picture thread";
  }

 private:
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  int iteration0_ = 0;
};

}  // namespace

int run_window(WindowOptions o) {
  glfwSetErrorCallback(glfw_error);
  if (!glfwInit()) {
    std::cerr << "error: could not initialise GLFW (is there a display? DISPLAY="
              << (std::getenv("DISPLAY") ? std::getenv("DISPLAY") : "") << ")\n";
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  // ImGui draws without depth or stencil, and llvmpipe rasterises into a buffer without them
  // faster (ui::Depth in frame_target.hpp). The pictures have targets of their own.
  glfwWindowHint(GLFW_DEPTH_BITS, 0);
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  GLFWwindow* window = glfwCreateWindow(o.width, o.height, "Empowered Skills Studio", nullptr, nullptr);
  if (!window) {
    std::cerr << "error: could not open a window with an OpenGL 3.3 core context\n";
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(o.vsync ? 1 : 0);
  int status = 0;
  try {
    ui::load_gl(reinterpret_cast<ui::GlProcLoader>(glfwGetProcAddress));

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    const std::filesystem::path dir = o.config_dir.empty() ? config_dir() : o.config_dir;
    // ImGui keeps the pointer: the string must live as long as the context.
    const std::string ini = dir.empty() ? std::string() : (dir / "imgui.ini").string();
    ImGui::GetIO().IniFilename = ini.empty() ? nullptr : ini.c_str();
    setup_imgui_style();
    glfwSetKeyCallback(window, key_callback);
    ImGui_ImplGlfw_InitForOpenGL(window, /*install_callbacks=*/true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    // A second context for the picture thread, with the hints the window's had.
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    GLFWwindow* hidden = glfwCreateWindow(16, 16, "pictures", nullptr, nullptr);
    glfwMakeContextCurrent(window);  // creating a window may leave its context current
    if (hidden) {
      o.app.picture_context = [hidden]() -> std::unique_ptr<PictureContext> {
        try {
          return std::make_unique<SurfacelessContext>(ui::make_egl_context_for_loaded_gl());
        } catch (const std::exception& e) {
          std::cerr << "warning: " << e.what() << "; pictures share the window's rasteriser\n";
          return std::make_unique<HiddenWindowContext>(hidden);
        }
      };
    } else {
      std::cerr << "warning: no second GL context; pictures are drawn on the UI thread\n";
    }
    {
      App app(std::move(o.app));
      WindowHooks hooks{&app};
      glfwSetWindowUserPointer(window, &hooks);
      glfwSetWindowRefreshCallback(window, refresh_callback);
      FrameStats stats, build_stats, swap_stats;  // whole frame; app.frame(); present and swap
      FrameStats shaded_stats;                    // percent of the pixels redrawn
      std::optional<SubBufferPresenter> sub_buffer =
          o.full_redraw || o.swap_buffers ? std::nullopt : SubBufferPresenter::for_window(window);
      RetainedFrame retained(o.full_redraw, sub_buffer ? KeptIn::window_back_buffer : KeptIn::own_framebuffer);
      using seconds = std::chrono::duration<double>;
      FramePacer pacer(o.max_fps, o.idle_fps, std::chrono::steady_clock::now());
      LearnerRate learner_rate;
      for (int frame = 0; !glfwWindowShouldClose(window) && !app.quit_requested(); ++frame) {
        const auto t0 = std::chrono::steady_clock::now();
        if (frame == o.warmup_frames) learner_rate.start(app);
        glfwPollEvents();
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        sample_font_for_this_frame();
        ImGui::NewFrame();
        const auto tb = std::chrono::steady_clock::now();
        app.frame();
        ImGui::Render();
        const auto te = std::chrono::steady_clock::now();
        int fw = 0, fh = 0;
        glfwGetFramebufferSize(window, &fw, &fh);
        if (sub_buffer && sub_buffer->follow_size(fw, fh)) hooks.exposed = true;
        const bool drew = retained.draw(*ImGui::GetDrawData(), kWindowBackground);
        if (frame >= o.warmup_frames) shaded_stats.add(100.0 * retained.last_share());
        const bool last = o.quit_after_frames >= 0 && frame + 1 >= o.quit_after_frames;
        std::optional<std::filesystem::path> shot = app.take_window_screenshot_request();
        if (last && !o.screenshot.empty()) shot = o.screenshot;
        // A frame that changed nothing is not presented: the window still shows the last one (a
        // copy of the kept frame costs 3-4 ms of rasteriser time at 1280x720). The window system
        // says when it lost the window's pixels (the refresh callback: exposed, resized).
        const bool present = drew || hooks.exposed || shot;
        const bool exposed = hooks.exposed;
        hooks.exposed = false;
        const auto ts = std::chrono::steady_clock::now();
        if (present && !sub_buffer) {
          retained.present(0);
          glViewport(0, 0, fw, fh);
        }
        if (shot) {
          try {
            ui::write_png(*shot, read_back_buffer(fw, fh));
            app.screenshot_done(*shot, "");
          } catch (const std::exception& e) {
            app.screenshot_done(*shot, e.what());
            if (last) status = 1;
          }
        }
        if (sub_buffer) {
          // The back buffer is the kept frame: only what changed goes to the screen, all of it
          // when the window system lost the window's pixels.
          if (exposed) {
            sub_buffer->copy({PixelRect{0, 0, fw, fh}}, fh);
          } else if (drew) {
            sub_buffer->copy(retained.damage(), fh);
          }
        } else if (present) {
          glfwSwapBuffers(window);
        }
        app.after_swap();
        const auto t1 = std::chrono::steady_clock::now();
        using ms_d = std::chrono::duration<double, std::milli>;
        const double ms = ms_d(t1 - t0).count();
        app.set_frame_time(ms);
        if (frame >= o.warmup_frames) {
          stats.add(ms);
          build_stats.add(ms_d(te - tb).count());
          swap_stats.add(ms_d(t1 - ts).count());
        }
        if (last) break;
        if (o.vsync) {
          auto now = std::chrono::steady_clock::now();
          app.set_idle(pacer.idle(now));
          auto next = pacer.next_frame(t0, now);
          while (now < next) {
            glfwWaitEventsTimeout(seconds(next - now).count());
            // Woken before the deadline: input arrived (its callbacks have queued it for ImGui,
            // which reads every event queued by the next frame).
            const auto woke = std::chrono::steady_clock::now();
            if (woke + std::chrono::milliseconds(1) < next) {
              pacer.input(woke);
              next = pacer.next_frame(t0, woke);
            }
            now = woke;
          }
        }
      }
      if (o.report_frame_times) {
        std::cout << stats.report() << "\n  of which app.frame() (panels, pictures): median "
                  << build_stats.percentile(50) << " ms, p95 " << build_stats.percentile(95) << " ms; present: median "
                  << swap_stats.percentile(50) << " ms, p95 " << swap_stats.percentile(95)
                  << " ms; pixels redrawn: median " << shaded_stats.percentile(50) << " %, p95 "
                  << shaded_stats.percentile(95) << " %\n"
                  << learner_rate.report(app) << std::endl;
      }
      glfwSetWindowUserPointer(window, nullptr);
    }  // the app (and its picture thread) is gone before its context's window
    if (hidden) glfwDestroyWindow(hidden);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    status = 1;
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}

}  // namespace es::studio

#pragma once
// EGL surfaceless backend of HeadlessContext (Mesa's EGL_MESA_platform_surfaceless, llvmpipe
// without a GPU): the headless path for Mesa >= 25.1, which removed OSMesa. libEGL is opened at
// run time, never linked, so that nothing of it is loaded next to OSMesa unless asked for.
#include <memory>

#include "ui/headless/headless_context.hpp"

namespace es::ui {
// Throws std::runtime_error naming the step that failed (no libEGL.so.1, no surfaceless platform,
// no OpenGL 3.3 core context).
std::unique_ptr<HeadlessContext> make_egl_context();
// A context for another thread of a process whose GL functions are already loaded (the
// window's picture thread, ui/studio/picture_thread.hpp): made current on the calling thread,
// glad left as it is (loading it again would write the pointers another thread is calling
// through), and refused with std::runtime_error unless EGL gives the entry points glad holds.
// A surfaceless display is an llvmpipe screen of its own, with its own rasteriser threads,
// started on the thread that opens it, at that thread's priority.
std::unique_ptr<HeadlessContext> make_egl_context_for_loaded_gl();
}  // namespace es::ui

#pragma once
// How the window's font atlas is sampled. The UI font is baked at the size it is drawn at and
// every glyph placed on whole pixels (setup_imgui_style: no horizontal oversampling, advances
// snapped), so each texel of a glyph falls on one pixel: sampled nearest, a glyph is drawn as
// sampled linear (tests/studio/font_sampling_test.cpp), and llvmpipe reads one texel a pixel
// instead of four. A learning window's rasteriser time went from 0.40 to 0.26-0.28 ms an idle
// frame (table tennis, three interleaved runs), most of it the samples table's new numbers.
// Under a framebuffer scale other than 1 a texel covers several pixels: linear then. ImGui's
// lines anti-aliased by texture need linear sampling; the style draws them as geometry instead.
#include <imgui.h>

namespace es::studio {

enum class FontSampling { nearest, linear };

// Sets the sampling of the current ImGui context's font texture (made by the OpenGL3 backend's
// NewFrame), leaving the texture bound to GL_TEXTURE_2D as it found it.
void sample_font(FontSampling sampling);
// Each frame, after the backends' NewFrame: nearest where a texel is a pixel
// (io.DisplayFramebufferScale of 1), else linear.
void sample_font_for_this_frame();

}  // namespace es::studio

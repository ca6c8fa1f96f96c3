// The window's font atlas sampled nearest (ui/studio/font_sampling.hpp): the window, its tables
// of numbers included, is the same byte for byte as sampled linear. That holds only while every
// glyph's texels fall one on a pixel and no line is anti-aliased by the atlas: with ImGui's
// default oversampling (glyphs placed to a third of a pixel) 22337 pixels differ, with one texel
// a pixel but advances not snapped 26138, with lines drawn from the atlas 72 (the checkmarks).
// And nearest is chosen only where a texel is a pixel.
#include "ui/studio/font_sampling.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cstdint>

#include "tests/studio/headless_app.hpp"
#include "ui/export/image_compare.hpp"
#include "ui/gl/gl.hpp"

namespace es::studio::testing {
namespace {

GLint font_filter() {
  GLint bound = 0, filter = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<std::intptr_t>(ImGui::GetIO().Fonts->TexID)));
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &filter);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(bound));
  return filter;
}

TEST(FontSampling, TheWindowSampledNearestEqualsItSampledLinear) {
  AppOptions o = test_options("table-tennis", 20);
  o.config.algorithm = "reps";
  HeadlessApp h(std::move(o));
  h.state().learners.step();
  ASSERT_TRUE(h.state().learners.at(0).wait_for_iteration(1, std::chrono::seconds(120)));
  h.frame(3);  // the samples table with its numbers
  sample_font(FontSampling::linear);
  const ui::Image linear = h.whole_redraw();
  sample_font(FontSampling::nearest);
  const ui::Image nearest = h.whole_redraw();
  ASSERT_EQ(linear.rgba.size(), nearest.rgba.size());
  EXPECT_EQ(ui::compare_images(linear, nearest, ui::Tolerance{0, 0.0}).differing, 0);
}

TEST(FontSampling, NearestOnlyWhereATexelIsAPixel) {
  HeadlessApp h(test_options("reacher", 20));
  h.frame();
  EXPECT_EQ(font_filter(), GL_NEAREST);
  ImGui::GetIO().DisplayFramebufferScale = ImVec2(2, 2);
  glBindTexture(GL_TEXTURE_2D, 0);
  sample_font_for_this_frame();
  EXPECT_EQ(font_filter(), GL_LINEAR);
  GLint bound = -1;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  EXPECT_EQ(bound, 0) << "the binding it found is left";
  ImGui::GetIO().DisplayFramebufferScale = ImVec2(1, 1);
  sample_font_for_this_frame();
  EXPECT_EQ(font_filter(), GL_NEAREST);
}

}  // namespace
}  // namespace es::studio::testing

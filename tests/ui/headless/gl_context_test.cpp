// The headless context, the single glad loader and the multisampled render target.
#include <gtest/gtest.h>

#include <string>
#include <thread>

#include "engine/core/error.hpp"
#include "tests/ui/golden.hpp"
#include "tests/ui/test_renderer.hpp"
#include "ui/draw/debug_draw.hpp"
#include "ui/gl/frame_target.hpp"
#include "ui/gl/gl.hpp"
#include "ui/gl/shader_sources.hpp"
#include "ui/headless/egl_context.hpp"

namespace es::ui {
namespace {

TEST(HeadlessContext, GivesCoreProfile33ThroughGlad) {
  OffscreenRenderer& r = testing::renderer();
  EXPECT_GE(r.info().major * 10 + r.info().minor, 33);
  EXPECT_FALSE(r.info().renderer.empty());
  GLint mask = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  EXPECT_TRUE(mask & GL_CONTEXT_CORE_PROFILE_BIT);
}

TEST(HeadlessContext, UnknownBackendIsAnError) {
  EXPECT_THROW(make_headless_context("vulkan"), InputError);
}

// The renderer of this test binary is made on $ES_GL's backend (auto: OSMesa here); ctest runs the
// view goldens once more with ES_GL=egl (tests/ui/egl_goldens.sh).
TEST(HeadlessContext, ReportsTheBackendItWasAskedFor) {
  const std::string asked = default_headless_backend();
  OffscreenRenderer& r = testing::renderer();
  EXPECT_EQ(r.backend(), asked == "auto" ? "osmesa" : asked);
  EXPECT_NE(r.info().renderer.find("llvmpipe"), std::string::npos) << r.info().renderer;
}

// The window's picture thread: a second thread gets an EGL context of its own and draws through
// the entry points already loaded (GLVND's dispatch stubs call the context current on each
// thread). Only when this binary's functions came from EGL (ES_GL=egl, tests/ui/egl_goldens.sh):
// OSMesa's entry points are its own, and libEGL is never loaded next to it.
TEST(HeadlessContext, ASecondThreadDrawsInAContextOfItsOwnThroughTheLoadedFunctions) {
  OffscreenRenderer& r = testing::renderer();
  if (r.backend() != "egl") GTEST_SKIP() << "the renderer is " << r.backend() << ", not egl";
  Image drawn;
  std::string error;
  std::thread second([&] {
    try {
      const auto context = make_egl_context_for_loaded_gl();
      FrameTarget target(8, 4, 1);
      target.begin(0, 1, 0, 1);
      target.resolve();
      drawn = target.read_pixels();
    } catch (const std::exception& e) {
      error = e.what();
    }
  });
  second.join();
  ASSERT_EQ(error, "");
  ASSERT_EQ(drawn.width, 8);
  EXPECT_EQ(drawn.pixel(3, 2)[0], 0);
  EXPECT_EQ(drawn.pixel(3, 2)[1], 255);
  // This thread's context is untouched: it still draws its own picture.
  DrawList dl;
  dl.begin_overlay(16, 8);
  dl.rect_filled(0, 0, 16, 8, Color::rgb(0xff0000));
  const Image mine = r.render(dl, 16, 8, Color::rgb(0x0000ff));
  EXPECT_EQ(mine.pixel(8, 4)[0], 255);
  EXPECT_EQ(mine.pixel(8, 4)[1], 0);
}

TEST(ShaderSources, EveryShaderIsEmbedded) {
  EXPECT_GE(shader_sources().size(), 9u);
  EXPECT_NE(shader_source("point.geom.glsl").find("#version 330 core"), std::string_view::npos);
  EXPECT_THROW(shader_source("missing.glsl"), std::runtime_error);
}

TEST(FrameTarget, ClearsAndReadsBackTopRowFirst) {
  OffscreenRenderer& r = testing::renderer();
  DrawList dl;
  dl.begin_overlay(64, 32);
  dl.rect_filled(0, 0, 64, 8, Color::rgb(0xff0000));  // top band
  const Image img = r.render(dl, 64, 32, Color::rgb(0x0000ff));
  ASSERT_EQ(img.width, 64);
  ASSERT_EQ(img.height, 32);
  EXPECT_EQ(img.pixel(10, 2)[0], 255);  // red at the top
  EXPECT_EQ(img.pixel(10, 2)[2], 0);
  EXPECT_EQ(img.pixel(10, 30)[2], 255);  // blue background below
  EXPECT_GE(r.target().samples(), 1);
}

TEST(FrameTarget, PrimitivesGolden) {
  OffscreenRenderer& r = testing::renderer();
  DrawList dl;
  dl.begin_overlay(320, 200);
  dl.rect_filled(20, 20, 140, 100, Color::rgb(0x9ecae1));
  dl.circle_filled({230, 60}, 40, Color::rgb(0xfdae6b));
  for (int i = 0; i < 6; ++i) {
    dl.line(Eigen::Vector2f(20.0f, 120.0f + 12.0f * i), Eigen::Vector2f(300.0f, 110.0f + 16.0f * i), series_color(i),
            0.5f + i);
  }
  for (int i = 0; i < 8; ++i)
    dl.point(Eigen::Vector2f(30.0f + 35.0f * i, 190.0f), series_color(i), 3.0f + i, colors::kBlack);
  default_font().draw(dl, {160, 4}, "Primitives: lines, points, text β μ", {.size = 16, .align_x = 0.5f});
  const Image img = r.render(dl, 320, 200);
  const std::string msg = testing::check_golden("primitives", img);
  EXPECT_TRUE(msg.empty()) << msg;
}

// The window's frames are drawn into targets without depth (ui::Depth): such a target has no
// depth attachment, and 2-D drawing into it gives the very pixels it gives with one.
TEST(FrameTarget, AColourOnlyTargetHasNoDepthBufferAndDraws2DAlike) {
  testing::renderer();  // its context current
  DrawList dl;
  dl.begin_overlay(96, 64);
  dl.rect_filled(8, 8, 60, 40, Color::rgb(0x9ecae1));
  dl.circle_filled({70, 30}, 20, Color::rgb(0xfdae6b));
  dl.line(Eigen::Vector2f(4.0f, 60.0f), Eigen::Vector2f(92.0f, 4.0f), series_color(2), 2.5f);
  default_font().draw(dl, {48, 44}, "β = 1.5", {.size = 14, .align_x = 0.5f});
  DebugDraw dd;
  for (const int samples : {1, 4}) {
    Image drawn[2];
    for (const Depth depth : {Depth::with_depth, Depth::colour_only}) {
      FrameTarget target(96, 64, samples, depth);
      EXPECT_EQ(target.depth(), depth);
      target.begin(1, 1, 1, 1);
      GLint type = -1;
      glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE,
                                            &type);
      EXPECT_EQ(type, depth == Depth::with_depth ? GL_RENDERBUFFER : GL_NONE) << samples << " samples";
      dd.draw(dl, 96, 64);
      target.resolve();
      drawn[depth == Depth::with_depth ? 0 : 1] = target.read_pixels();
      EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    }
    EXPECT_EQ(drawn[0].rgba, drawn[1].rgba) << samples << " samples";
    EXPECT_NE(drawn[1].pixel(20, 20)[0], 255);  // something was drawn
  }
}

}  // namespace
}  // namespace es::ui

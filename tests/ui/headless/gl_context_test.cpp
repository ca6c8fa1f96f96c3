// The headless context, the single glad loader and the multisampled render target.
#include <gtest/gtest.h>

#include "engine/core/error.hpp"
#include "tests/ui/golden.hpp"
#include "tests/ui/test_renderer.hpp"
#include "ui/gl/gl.hpp"
#include "ui/gl/shader_sources.hpp"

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

}  // namespace
}  // namespace es::ui

// Where an opaque picture hides what is under it (ui/studio/draw_passes.hpp): the covers found
// in ImGui frames built without GL, and the passes planned around them, every damaged pixel in
// exactly one pass. RetainedFrame.EveryFrameDrawnWhereItChangedEqualsItDrawnWhole checks the
// pixels these passes draw against the frame drawn whole.
#include "ui/studio/draw_passes.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "tests/studio/imgui_without_gl.hpp"

using es::studio::DrawPass;
using es::studio::find_covers;
using es::studio::OpaqueCover;
using es::studio::PixelRect;
using es::studio::plan_passes;

namespace {

ImTextureID texture(std::intptr_t name) {
  return reinterpret_cast<ImTextureID>(name);
}

// For each pixel of a w x h display, the passes that hold it.
std::vector<std::vector<const DrawPass*>> holders(const std::vector<DrawPass>& passes, int w, int h) {
  std::vector<std::vector<const DrawPass*>> at(static_cast<std::size_t>(w * h));
  for (const DrawPass& p : passes) {
    for (int y = p.rect.y0; y < p.rect.y1; ++y)
      for (int x = p.rect.x0; x < p.rect.x1; ++x) at[static_cast<std::size_t>(y * w + x)].push_back(&p);
  }
  return at;
}

TEST(DrawPasses, ACoverTakesItsPartOfARectangleAndEverythingElseIsDrawnOnceAsBefore) {
  const std::vector<PixelRect> damage = {{0, 0, 200, 150}};
  const std::vector<OpaqueCover> covers = {{5, {20, 30, 180, 140}}};
  const std::vector<DrawPass> passes = plan_passes(damage, covers);
  const auto at = holders(passes, 200, 150);
  for (int y = 0; y < 150; ++y) {
    for (int x = 0; x < 200; ++x) {
      const auto& h = at[static_cast<std::size_t>(y * 200 + x)];
      ASSERT_EQ(h.size(), 1u) << "pixel " << x << ", " << y;
      const bool hidden = x >= 20 && x < 180 && y >= 30 && y < 140;
      EXPECT_EQ(h[0]->first, hidden ? 5u : 0u) << "pixel " << x << ", " << y;
      EXPECT_EQ(h[0]->clear, !hidden);  // the cover writes every pixel it holds
    }
  }
  // Outside every damaged rectangle, no pass: a cover does not add damage.
  const auto none = plan_passes({{0, 0, 10, 10}}, {{5, {20, 30, 180, 140}}});
  ASSERT_EQ(none.size(), 1u);
  EXPECT_EQ(none[0].first, 0u);
}

// Two damaged rectangles that overlap over a cover (two changed pieces of one picture): each
// pixel still in one pass only. A pass over a cover draws what lies over the cover without
// clearing, so a pixel in two passes had a translucent box over the scene blended twice.
TEST(DrawPasses, OverlappingDamageOverACoverIsDrawnInOnePassAPixel) {
  const std::vector<PixelRect> damage = {{20, 20, 90, 120}, {60, 100, 180, 140}, {150, 0, 160, 10}};
  const std::vector<OpaqueCover> covers = {{4, {0, 0, 200, 150}}};
  const auto at = holders(plan_passes(damage, covers), 200, 150);
  for (int y = 0; y < 150; ++y) {
    for (int x = 0; x < 200; ++x) {
      bool damaged = false;
      for (const PixelRect& r : damage) damaged = damaged || r.contains(x, y);
      const std::size_t n = at[static_cast<std::size_t>(y * 200 + x)].size();
      if (damaged) {
        ASSERT_EQ(n, 1u) << "pixel " << x << ", " << y;
      } else {
        ASSERT_LE(n, 1u) << "pixel " << x << ", " << y;
      }
    }
  }
  // Unions of unions: a chain of three, each overlapping the next, is one rectangle.
  EXPECT_EQ(es::studio::without_overlaps({{0, 0, 10, 10}, {20, 0, 30, 10}, {5, 5, 25, 8}, {50, 50, 60, 60}}),
            (std::vector<PixelRect>{{0, 0, 30, 10}, {50, 50, 60, 60}}));
  EXPECT_EQ(es::studio::without_overlaps({{0, 0, 10, 10}, {10, 0, 20, 10}, {3, 3, 3, 9}}),
            (std::vector<PixelRect>{{0, 0, 10, 10}, {10, 0, 20, 10}}));  // touching is not overlapping
}

TEST(DrawPasses, WhereCoversOverlapTheLastDrawnWinsAndASmallOverlapIsNotWorthAPass) {
  // Cover 2 (command 9) is drawn after cover 1 (command 3), over part of it.
  const std::vector<OpaqueCover> covers = {{3, {0, 0, 120, 100}}, {9, {60, 40, 200, 150}}};
  const auto passes = plan_passes({{0, 0, 200, 150}}, covers);
  const auto at = holders(passes, 200, 150);
  const auto first_at = [&](int x, int y) { return at[static_cast<std::size_t>(y * 200 + x)].at(0)->first; };
  EXPECT_EQ(first_at(100, 80), 9u);  // in both
  EXPECT_EQ(first_at(10, 10), 3u);   // in the first only
  EXPECT_EQ(first_at(190, 10), 0u);  // in neither
  for (const auto& h : at) ASSERT_EQ(h.size(), 1u);
  // 60 x 60 pixels of damage over a cover: 3600, fewer than kMinCoverArea (4096).
  const auto small = plan_passes({{0, 0, 60, 60}}, {{4, {0, 0, 500, 500}}});
  ASSERT_EQ(small.size(), 1u);
  EXPECT_EQ(small[0].first, 0u);
  EXPECT_TRUE(small[0].clear);
}

TEST(DrawPasses, ARectangleIsSplitOnlyAroundACoverThatHoldsHalfOfIt) {
  // A whole frame with a picture in a fifth of it: one pass (each pass walks every command that
  // reaches into it; five of them cost more than the shading saved).
  const auto whole = plan_passes({{0, 0, 1280, 720}}, {{7, {300, 80, 840, 430}}});
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_EQ(whole[0].first, 0u);
  // The picture's own rectangle, a pixel of margin around it (as FrameDamage reports it).
  const auto arrived = plan_passes({{299, 79, 841, 431}}, {{7, {300, 80, 840, 430}}});
  ASSERT_EQ(arrived.size(), 5u);
  EXPECT_EQ(arrived[0].rect, (PixelRect{300, 80, 840, 430}));
  EXPECT_EQ(arrived[0].first, 7u);
}

TEST(DrawPasses, ManyCoversStayWithinThePassLimitAndStillDrawEveryPixelOnce) {
  // Six damaged rectangles, each nearly all cover: five passes each unbounded, 30.
  std::vector<PixelRect> damage;
  std::vector<OpaqueCover> covers;
  for (int i = 0; i < 6; ++i) {
    const int x = i * 120;
    damage.push_back({x, 0, x + 100, 100});
    covers.push_back({static_cast<std::size_t>(i + 1), {x + 5, 5, x + 95, 95}});
  }
  damage.push_back({40, 40, 60, 60});  // inside the first: planned with it, drawn once
  const auto passes = plan_passes(damage, covers);
  EXPECT_LE(passes.size(), es::studio::kMaxPasses);
  int covered = 0;
  for (const DrawPass& p : passes) covered += p.first > 0;
  EXPECT_GE(covered, 3);
  EXPECT_LT(covered, 6);  // the limit left some rectangles whole
  const auto at = holders(passes, 720, 100);
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 720; ++x) {
      const bool damaged = x % 120 < 100;
      ASSERT_EQ(at[static_cast<std::size_t>(y * 720 + x)].size(), damaged ? 1u : 0u) << x << ", " << y;
    }
  }
}

class CoverFrames : public ::testing::Test {
 protected:
  // The covers of the frame `ui` draws in a window at (10, 10), textures 7 and 8 opaque.
  std::vector<OpaqueCover> covers(const std::function<void()>& ui) {
    std::vector<OpaqueCover> c;
    for (int i = 0; i < 3; ++i) {  // ImGui measures a new window in its first frames
      ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
      ImGui::NewFrame();
      ImGui::SetNextWindowPos(ImVec2(10, 10));
      ImGui::SetNextWindowSize(ImVec2(300, 250));
      ImGui::Begin("w", nullptr, ImGuiWindowFlags_NoDecoration);
      ui();
      ImGui::End();
      ImGui::Render();
      c = find_covers(*ImGui::GetDrawData(), [](ImTextureID t) { return t == texture(7) || t == texture(8); });
    }
    return c;
  }
  es::studio::testing::ImGuiWithoutGl imgui_;
};

TEST_F(CoverFrames, AnImageOfAnOpaqueTextureIsACoverOfItsPixels) {
  ImVec2 at;
  const auto c = covers([&] {
    ImGui::Text("above");
    at = ImGui::GetCursorScreenPos();
    ImGui::Image(texture(7), ImVec2(64, 48));
  });
  ASSERT_EQ(c.size(), 1u);
  const int x = static_cast<int>(at.x), y = static_cast<int>(at.y);
  ASSERT_EQ(at.x, static_cast<float>(x));  // ImGui lays out on whole pixels
  EXPECT_EQ(c[0].rect, (PixelRect{x, y, x + 64, y + 48}));
  EXPECT_GT(c[0].command, 0u);  // the window's background and the text come first
}

TEST_F(CoverFrames, NoCoverForATextureNotVouchedForATintedImageOrAQuadThatIsNotARectangle) {
  EXPECT_TRUE(covers([] { ImGui::Image(texture(9), ImVec2(64, 48)); }).empty());
  EXPECT_TRUE(covers([] {
                ImGui::Image(texture(7), ImVec2(64, 48), ImVec2(0, 0), ImVec2(1, 1), ImVec4(1, 1, 1, 0.5f));
              }).empty());
  EXPECT_TRUE(covers([] {
                ImDrawList* dl = ImGui::GetWindowDrawList();
                dl->AddImageQuad(texture(7), ImVec2(50, 50), ImVec2(150, 60), ImVec2(140, 160), ImVec2(40, 150));
              }).empty());
  // Two triangles on the box's corners that leave out the same corner: half the box drawn twice.
  EXPECT_TRUE(covers([] {
                ImDrawList* dl = ImGui::GetWindowDrawList();
                dl->PushTextureID(texture(7));
                dl->PrimReserve(6, 6);
                const ImVec2 uv(0, 0);
                for (int t = 0; t < 2; ++t) {
                  dl->PrimVtx(ImVec2(50, 50), uv, IM_COL32_WHITE);
                  dl->PrimVtx(ImVec2(150, 50), uv, IM_COL32_WHITE);
                  dl->PrimVtx(ImVec2(150, 150), uv, IM_COL32_WHITE);
                }
                dl->PopTextureID();
              }).empty());
  // Two images of one texture in a row make one command of twelve indices: not one quad.
  EXPECT_TRUE(covers([] {
                ImDrawList* dl = ImGui::GetWindowDrawList();
                dl->AddImage(texture(8), ImVec2(50, 50), ImVec2(100, 100));
                dl->AddImage(texture(8), ImVec2(120, 50), ImVec2(170, 100));
              }).empty());
}

TEST_F(CoverFrames, ACoverIsClippedToItsCommandAndHoldsOnlyPixelsWhoseCentresItCovers) {
  const auto clipped = covers([] {
    ImGui::BeginChild("c", ImVec2(100, 80));
    ImGui::Image(texture(7), ImVec2(300, 300));  // larger than the child: clipped to it
    ImGui::EndChild();
  });
  ASSERT_EQ(clipped.size(), 1u);
  EXPECT_LE(clipped[0].rect.x1 - clipped[0].rect.x0, 100);
  EXPECT_LE(clipped[0].rect.y1 - clipped[0].rect.y0, 80);
  const auto fractional =
      covers([] { ImGui::GetWindowDrawList()->AddImage(texture(7), ImVec2(50.5f, 60.25f), ImVec2(150.5f, 160.75f)); });
  ASSERT_EQ(fractional.size(), 1u);
  EXPECT_EQ(fractional[0].rect, (PixelRect{51, 61, 150, 160}));
}

// A cover's texels are copied instead of shaded only where the quad shows them one to a pixel.
TEST_F(CoverFrames, ACoverShowsItsTextureOneTexelToAPixelOnlyAtItsOwnSizeOnWholePixelsAndUpright) {
  ImVec2 at;
  const auto c = covers([&] {
    at = ImGui::GetCursorScreenPos();
    ImGui::Image(texture(7), ImVec2(64, 48));
  });
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].texture, texture(7));
  EXPECT_EQ(c[0].quad_min.x, at.x);
  EXPECT_EQ(c[0].quad_min.y, at.y);
  EXPECT_TRUE(c[0].one_texel_per_pixel(64, 48));
  EXPECT_FALSE(c[0].one_texel_per_pixel(65, 48));  // a picture shown stretched (before a resize)
  EXPECT_FALSE(c[0].one_texel_per_pixel(64, 47));
  const auto flipped = covers([] { ImGui::Image(texture(7), ImVec2(64, 48), ImVec2(0, 1), ImVec2(1, 0)); });
  ASSERT_EQ(flipped.size(), 1u);
  EXPECT_FALSE(flipped[0].one_texel_per_pixel(64, 48));  // rows bottom first: not a copy of rows
  const auto part = covers([] { ImGui::Image(texture(7), ImVec2(64, 48), ImVec2(0, 0), ImVec2(0.5f, 1)); });
  ASSERT_EQ(part.size(), 1u);
  EXPECT_FALSE(part[0].one_texel_per_pixel(64, 48));
  const auto fractional =
      covers([] { ImGui::GetWindowDrawList()->AddImage(texture(7), ImVec2(50.5f, 60), ImVec2(114.5f, 108)); });
  ASSERT_EQ(fractional.size(), 1u);
  EXPECT_FALSE(fractional[0].one_texel_per_pixel(64, 48));
}

}  // namespace

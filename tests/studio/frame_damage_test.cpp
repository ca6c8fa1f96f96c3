// Which pixels a frame changes (ui/studio/frame_damage.hpp), on ImGui frames built without GL:
// an unchanged frame has none, a changed number only its own line, and what the draw lists
// cannot show exactly (a raised window, a callback, a new size) is the whole display.
#include "ui/studio/frame_damage.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "tests/studio/imgui_without_gl.hpp"

using es::studio::FrameDamage;
using es::studio::PixelRect;

namespace {

class ImGuiFrames : public ::testing::Test {
 protected:
  void size(float w, float h) { ImGui::GetIO().DisplaySize = ImVec2(w, h); }
  // One frame of `ui`, compared with the last one.
  std::vector<PixelRect> frame(const std::function<void()>& ui) {
    ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
    ImGui::NewFrame();
    ui();
    ImGui::Render();
    return damage.compare(*ImGui::GetDrawData());
  }
  // Frames of `ui` until a new window has settled (ImGui hides one for its first frames while it
  // measures it); the last one's damage.
  std::vector<PixelRect> settle(const std::function<void()>& ui) {
    std::vector<PixelRect> r;
    for (int i = 0; i < 4; ++i) r = frame(ui);
    return r;
  }
  // A window at a fixed place with three lines; the middle one shows `n`. Records each line's
  // rectangle.
  void lines(int n, const char* name = "w", ImVec2 pos = ImVec2(10, 10)) {
    ImGui::SetNextWindowPos(pos);
    ImGui::SetNextWindowSize(ImVec2(200, 120));
    ImGui::Begin(name);
    ImGui::Text("the first line");
    first = item();
    ImGui::Text("iteration %d", n);
    middle = item();
    ImGui::Text("the last line");
    last = item();
    ImGui::End();
  }
  static PixelRect item() {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    return {static_cast<int>(a.x), static_cast<int>(a.y), static_cast<int>(std::ceil(b.x)),
            static_cast<int>(std::ceil(b.y))};
  }
  static std::int64_t area(const std::vector<PixelRect>& rects) {
    std::int64_t a = 0;
    for (const PixelRect& r : rects) a += r.area();
    return a;
  }
  static bool meets(const std::vector<PixelRect>& rects, const PixelRect& r) {
    for (const PixelRect& q : rects) {
      if (!q.intersected(r).empty()) return true;
    }
    return false;
  }

  FrameDamage damage;
  PixelRect first, middle, last;
  const std::vector<PixelRect> whole{PixelRect{0, 0, 400, 300}};

 private:
  es::studio::testing::ImGuiWithoutGl imgui_;
};

TEST_F(ImGuiFrames, TheFirstFrameIsWholeAndAnUnchangedOneHasNoDamage) {
  EXPECT_EQ(frame([&] { lines(5); }), whole);
  settle([&] { lines(5); });
  EXPECT_TRUE(frame([&] { lines(5); }).empty());
  EXPECT_TRUE(frame([&] { lines(5); }).empty());
}

TEST_F(ImGuiFrames, AChangedNumberDamagesItsOwnLineOnly) {
  settle([&] { lines(5); });
  const auto rects = frame([&] { lines(6); });  // same length: triangle k against triangle k
  ASSERT_FALSE(rects.empty());
  EXPECT_TRUE(meets(rects, middle));
  EXPECT_FALSE(meets(rects, first));
  EXPECT_FALSE(meets(rects, last));
  EXPECT_LT(area(rects), middle.area());  // only the glyph that changed, not the whole line
}

TEST_F(ImGuiFrames, TextThatGrowsDamagesTheChangeNotWhatPrecedesOrFollowsIt) {
  settle([&] { lines(9); });
  const auto rects = frame([&] { lines(10); });  // one glyph more: the counts differ
  EXPECT_TRUE(meets(rects, middle));
  EXPECT_FALSE(meets(rects, first));
  EXPECT_FALSE(meets(rects, last));
}

TEST_F(ImGuiFrames, ARaisedWindowANewSizeAndInvalidateRedrawEverything) {
  const auto two = [&](int raised) {
    lines(1, "a", ImVec2(10, 10));
    lines(1, "b", ImVec2(100, 60));  // overlaps "a"
    if (raised >= 0) ImGui::SetWindowFocus(raised == 0 ? "a" : "b");
  };
  settle([&] { two(-1); });
  EXPECT_TRUE(frame([&] { two(-1); }).empty());
  // Raising "a" reorders the lists in this frame or the next (ImGui applies focus as it goes).
  const auto raising = frame([&] { two(0); });
  EXPECT_TRUE(raising == whole || frame([&] { two(-1); }) == whole);
  settle([&] { two(-1); });
  EXPECT_TRUE(frame([&] { two(-1); }).empty());
  damage.invalidate();
  EXPECT_EQ(frame([&] { two(-1); }), whole);
  size(500, 300);
  EXPECT_EQ(frame([&] { two(-1); }), (std::vector<PixelRect>{{0, 0, 500, 300}}));
}

TEST_F(ImGuiFrames, ADrawCallbackRedrawsEverything) {
  const auto with_callback = [&] {
    lines(1);
    ImGui::GetForegroundDrawList()->AddCallback([](const ImDrawList*, const ImDrawCmd*) {}, nullptr);
  };
  settle(with_callback);
  EXPECT_EQ(frame(with_callback), whole);
}

TEST_F(ImGuiFrames, ManyChangesAreMergedIntoFewRectanglesThatHoldThemAll) {
  const auto grid = [&](int shift) {
    std::vector<PixelRect> dots;
    for (int i = 0; i < 20; ++i) {
      const float x = 15.0f + 18.0f * static_cast<float>(i % 5), y = 15.0f + 60.0f * static_cast<float>(i / 5);
      const float dx = (i % 3 == 0) ? static_cast<float>(shift) : 0.0f;
      ImGui::GetForegroundDrawList()->AddRectFilled(ImVec2(x + dx, y), ImVec2(x + dx + 4, y + 4), 0xff0000ff);
    }
  };
  settle([&] { grid(0); });
  const auto rects = frame([&] { grid(1); });
  EXPECT_LE(static_cast<int>(rects.size()), FrameDamage::kMaxRects);
  for (int i = 0; i < 20; i += 3) {
    const int x = 15 + 18 * (i % 5), y = 15 + 60 * (i / 5);
    const PixelRect moved{x, y, x + 5, y + 4};
    bool held = false;
    for (const PixelRect& r : rects) held = held || r.united(moved) == r;
    EXPECT_TRUE(held) << "dot " << i;
  }
}

TEST_F(ImGuiFrames, NonFiniteVerticesStayInsideTheDisplay) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  settle([&] { lines(1); });
  const auto rects = frame([&] {
    lines(1);
    ImGui::GetForegroundDrawList()->AddTriangleFilled(ImVec2(nan, 5), ImVec2(inf, -inf), ImVec2(3e38f, 1), 0xffffffff);
  });
  for (const PixelRect& r : rects) {
    EXPECT_FALSE(r.empty());
    EXPECT_EQ(r.intersected(whole[0]), r);
  }
}

}  // namespace

// Which pixels a frame changes (ui/studio/frame_damage.hpp), on ImGui frames built without GL:
// an unchanged frame has none, a changed number only its own line, two changes in one window
// only themselves, random edits never a pixel outside the damage, and what the draw lists
// cannot show exactly (a raised window, a callback, a new size) is the whole display.
#include "ui/studio/frame_damage.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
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

// A window whose first and last lines change (status lines at a panel's top and bottom): each
// change is damage, the lines between are not, whether the triangle counts stay equal (one
// number grows while the other shrinks) or not (both grow).
TEST_F(ImGuiFrames, TwoChangesInOneWindowDamageThemselvesNotTheLinesBetween) {
  PixelRect top, between, bottom;
  const auto window = [&](int a, int b) {
    ImGui::SetNextWindowPos(ImVec2(10, 10));
    ImGui::SetNextWindowSize(ImVec2(300, 200));
    ImGui::Begin("status");
    ImGui::Text("reward %d", a);
    top = item();
    ImGui::Text("a line that stays");
    between = item();
    ImGui::Button("a button that stays");
    between = between.united(item());
    ImGui::Text("another line that stays");
    between = between.united(item());
    ImGui::Text("frame %d ms", b);
    bottom = item();
    ImGui::End();
  };
  for (const auto& [grown, other] : {std::pair{10, 9}, std::pair{10, 100}}) {
    settle([&] { window(9, 10); });
    const auto rects = frame([&] { window(grown, other); });
    EXPECT_TRUE(meets(rects, top)) << other;
    EXPECT_TRUE(meets(rects, bottom)) << other;
    EXPECT_FALSE(meets(rects, between)) << other;
  }
}

// Random edits of a list of triangles (inserted, deleted, moved, some identical to others):
// every pixel outside the damage is reached by the same triangles, in the same order, in both
// frames (each triangle's pixel box, a superset of what it shades), so it is unchanged.
TEST_F(ImGuiFrames, RandomEditsChangeNoPixelOutsideTheDamage) {
  size(64, 48);
  ImGui::GetStyle().AntiAliasedFill = false;  // one triangle per AddTriangleFilled
  struct Tri {
    ImVec2 p[3];
    ImU32 colour;
  };
  std::mt19937 rng(7);
  const auto coord = [&](float hi) { return std::uniform_real_distribution<float>(-4.0f, hi + 4.0f)(rng); };
  const auto random_tri = [&] {
    const float x = coord(64), y = coord(48);
    Tri t{{ImVec2(x, y), ImVec2(x + coord(12) - 4, y + coord(8)), ImVec2(x + coord(8), y + coord(12) - 4)},
          0xff000000u | static_cast<ImU32>(rng() % 8)};
    return t;
  };
  const auto draw = [](const std::vector<Tri>& tris) {
    for (const Tri& t : tris) ImGui::GetForegroundDrawList()->AddTriangleFilled(t.p[0], t.p[1], t.p[2], t.colour);
  };
  // The triangles of the frame just rendered, as (corners, colour, clip) per list, in order.
  struct Drawn {
    ImDrawVert v[3];
    ImVec4 clip;
  };
  const auto drawn = [] {
    std::vector<std::vector<Drawn>> lists;
    const ImDrawData& d = *ImGui::GetDrawData();
    for (int l = 0; l < d.CmdListsCount; ++l) {
      const ImDrawList& list = *d.CmdLists[l];
      auto& out = lists.emplace_back();
      for (const ImDrawCmd& cmd : list.CmdBuffer) {
        for (unsigned i = 0; i + 2 < cmd.ElemCount; i += 3) {
          Drawn& t = out.emplace_back();
          for (int k = 0; k < 3; ++k) t.v[k] = list.VtxBuffer[cmd.VtxOffset + list.IdxBuffer[cmd.IdxOffset + i + k]];
          t.clip = cmd.ClipRect;
        }
      }
    }
    return lists;
  };
  // The triangles whose pixel box (within their clip) holds pixel (x, y), in draw order.
  const auto reaching = [](const std::vector<std::vector<Drawn>>& lists, int x, int y) {
    std::vector<const Drawn*> out;
    for (const auto& list : lists) {
      for (const Drawn& t : list) {
        const PixelRect box =
            es::studio::triangle_pixels(t.v[0].pos, t.v[1].pos, t.v[2].pos)
                .intersected({static_cast<int>(std::floor(t.clip.x)), static_cast<int>(std::floor(t.clip.y)),
                              static_cast<int>(std::ceil(t.clip.z)), static_cast<int>(std::ceil(t.clip.w))});
        if (x >= box.x0 && x < box.x1 && y >= box.y0 && y < box.y1) out.push_back(&t);
      }
    }
    return out;
  };
  const auto same = [](const std::vector<const Drawn*>& a, const std::vector<const Drawn*>& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                      [](const Drawn* p, const Drawn* q) { return std::memcmp(p, q, sizeof(Drawn)) == 0; });
  };
  int damaged_cases = 0;
  for (int c = 0; c < 150; ++c) {
    std::vector<Tri> before(40 + rng() % 40);
    for (Tri& t : before) t = random_tri();
    for (int k = 0; k < 6; ++k) before[rng() % before.size()] = before[rng() % before.size()];  // repeats
    std::vector<Tri> after = before;
    const int edits = 1 + static_cast<int>(rng() % 6);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % (after.size() + 1);
      switch (rng() % 4) {
        case 0:
          after.insert(after.begin() + static_cast<std::ptrdiff_t>(at), random_tri());
          break;
        case 1:
          if (at < after.size()) after.erase(after.begin() + static_cast<std::ptrdiff_t>(at));
          break;
        case 2:
          if (at < after.size()) after[at].p[1].x += 3.0f;
          break;
        default:
          if (at < after.size())
            after.insert(after.begin() + static_cast<std::ptrdiff_t>(at), after[rng() % after.size()]);
      }
    }
    settle([&] { draw(before); });
    const auto old_lists = drawn();
    const auto rects = frame([&] { draw(after); });
    const auto new_lists = drawn();
    damaged_cases += rects.empty() ? 0 : 1;
    for (int y = 0; y < 48; ++y) {
      for (int x = 0; x < 64; ++x) {
        bool inside = false;
        for (const PixelRect& r : rects) inside = inside || r.contains(x, y);
        if (!inside) {
          ASSERT_TRUE(same(reaching(old_lists, x, y), reaching(new_lists, x, y)))
              << "case " << c << " pixel " << x << ", " << y;
        }
      }
    }
  }
  EXPECT_GT(damaged_cases, 100);  // the edits did change frames
}

// A list that changed whole (every triangle one pixel on) is damage whole, and the search for
// where it agrees again stops at its budget instead of trying every place.
TEST_F(ImGuiFrames, AListThatChangedWholeCostsABoundedSearch) {
  ImGui::GetStyle().AntiAliasedFill = false;
  constexpr int n = 4000;
  const auto many = [&](float dx) {
    for (int i = 0; i < n; ++i) {
      const float x = 5.0f + static_cast<float>(i % 50) * 7.0f + dx, y = 5.0f + static_cast<float>(i / 50) * 3.5f;
      ImGui::GetForegroundDrawList()->AddTriangleFilled(ImVec2(x, y), ImVec2(x + 4, y), ImVec2(x, y + 3), 0xff00ff00);
    }
  };
  settle([&] { many(0.0f); });
  const auto rects = frame([&] { many(1.0f); });
  for (int i = 0; i < n; i += 7) {
    const float x = 6.0f + static_cast<float>(i % 50) * 7.0f, y = 5.0f + static_cast<float>(i / 50) * 3.5f;
    const PixelRect moved = es::studio::triangle_pixels(ImVec2(x, y), ImVec2(x + 4, y), ImVec2(x, y + 3));
    bool held = false;
    for (const PixelRect& r : rects) held = held || r.united(moved) == r;
    ASSERT_TRUE(held) << "triangle " << i;
  }
  EXPECT_LE(damage.last_resync_checks(),
            FrameDamage::kResyncBudget * 2 * n + 4 * FrameDamage::kResyncReach * FrameDamage::kResyncReach);
  EXPECT_GT(damage.last_resync_checks(), 0u);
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

// A picture's quad at whole pixels is damage exactly where it lies: nothing rounds its corners,
// so no margin (four one-pixel strips around each new picture were each a pass of their own). A
// triangle off the pixel grid keeps its pixel of margin on each side.
TEST_F(ImGuiFrames, APictureAtWholePixelsIsDamagedExactlyAndATriangleOffTheGridWithAMargin) {
  const auto picture = [&](int texture) {
    ImGui::GetForegroundDrawList()->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(texture)),
                                             ImVec2(40, 30), ImVec2(140, 90));
  };
  settle([&] { picture(1); });
  EXPECT_EQ(frame([&] { picture(2); }), (std::vector<PixelRect>{{40, 30, 140, 90}}));
  const auto off_grid = [&](float x) {
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    const ImDrawListFlags flags = dl->Flags;
    dl->Flags &= ~ImDrawListFlags_AntiAliasedFill;  // the triangle alone, no fringe
    dl->AddTriangleFilled(ImVec2(x, 10.5f), ImVec2(x + 20, 10.5f), ImVec2(x, 30.25f), 0xff00ff00);
    dl->Flags = flags;
  };
  settle([&] { off_grid(200.5f); });
  // [floor(min), ceil(max)) of each frame's triangle, a pixel wider on each side.
  std::vector<PixelRect> rects = frame([&] { off_grid(201.5f); });
  std::sort(rects.begin(), rects.end(), [](const PixelRect& p, const PixelRect& q) { return p.x0 < q.x0; });
  EXPECT_EQ(rects, (std::vector<PixelRect>{{199, 9, 222, 32}, {200, 9, 223, 32}}));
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

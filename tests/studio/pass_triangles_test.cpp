// A pass's triangles (ui/studio/pass_triangles.hpp), on ImGui frames built without GL: a pass
// keeps exactly the triangles whose whole-pixel boxes meet its rectangle, in order, and the
// frame's own buffers come back unchanged.
#include "ui/studio/pass_triangles.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "tests/studio/imgui_without_gl.hpp"

namespace {

using es::studio::PassTriangles;
using es::studio::PixelRect;

class PassTriangleFrames : public ::testing::Test {
 protected:
  // A frame whose only list is a window at the origin without background or decoration, where
  // `ui` draws into the window's draw list.
  ImDrawData& frame(const std::function<void(ImDrawList&)>& ui) {
    for (int i = 0; i < 2; ++i) {
      ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
      ImGui::NewFrame();
      ImGui::SetNextWindowPos(ImVec2(0, 0));
      ImGui::SetNextWindowSize(ImVec2(400, 300));
      ImGui::Begin("w", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground);
      ui(*ImGui::GetWindowDrawList());
      ImGui::End();
      ImGui::Render();
    }
    return *ImGui::GetDrawData();
  }
  // The window's list (the only one with anything in it).
  static ImDrawList& list(ImDrawData& d) {
    for (int l = 0; l < d.CmdListsCount; ++l) {
      if (d.CmdLists[l]->IdxBuffer.Size > 0) return *d.CmdLists[l];
    }
    ADD_FAILURE() << "no list with triangles";
    return *d.CmdLists[0];
  }
  // The indices the list's commands draw, in order (what the backend is handed).
  static std::vector<ImDrawIdx> drawn(const ImDrawList& l) {
    std::vector<ImDrawIdx> out;
    for (const ImDrawCmd& c : l.CmdBuffer) {
      if (c.ClipRect.z <= c.ClipRect.x || c.ClipRect.w <= c.ClipRect.y) continue;  // skipped by the backend
      for (unsigned e = 0; e < c.ElemCount; ++e) out.push_back(l.IdxBuffer[static_cast<int>(c.IdxOffset + e)]);
    }
    return out;
  }
  es::studio::testing::ImGuiWithoutGl imgui_;
};

// Three squares, two triangles each, in one command: A (20..40), B (100..140), C (200..220, 20..40).
void three_squares(ImDrawList& dl) {
  dl.AddRectFilled(ImVec2(20, 20), ImVec2(40, 40), IM_COL32(255, 0, 0, 255));
  dl.AddRectFilled(ImVec2(100, 100), ImVec2(140, 140), IM_COL32(0, 255, 0, 255));
  dl.AddRectFilled(ImVec2(200, 20), ImVec2(220, 40), IM_COL32(0, 0, 255, 255));
}

TEST_F(PassTriangleFrames, APassKeepsTheTrianglesThatMeetItsRectangleInOrderClippedToIt) {
  ImDrawData& d = frame(three_squares);
  ImDrawList& l = list(d);
  const std::vector<ImDrawIdx> all = drawn(l);
  ASSERT_EQ(all.size(), 18u);
  PassTriangles t;
  t.measure(d);
  ASSERT_TRUE(t.select(d, PixelRect{90, 90, 150, 150}, 0));
  EXPECT_EQ(drawn(l), std::vector<ImDrawIdx>(all.begin() + 6, all.begin() + 12));  // B only
  EXPECT_EQ(l.CmdBuffer[0].ClipRect.x, 90.0f);
  EXPECT_EQ(l.CmdBuffer[0].ClipRect.w, 150.0f);
  // A and C, B left out between them: their order kept.
  ASSERT_TRUE(t.select(d, PixelRect{30, 30, 210, 35}, 0));
  std::vector<ImDrawIdx> a_and_c(all.begin(), all.begin() + 6);
  a_and_c.insert(a_and_c.end(), all.begin() + 12, all.end());
  EXPECT_EQ(drawn(l), a_and_c);
  // Nothing there: no triangle, and the command is skipped.
  EXPECT_FALSE(t.select(d, PixelRect{300, 200, 320, 220}, 0));
  EXPECT_TRUE(drawn(l).empty());
  // A cover's pass draws from its command on: nothing before it.
  EXPECT_FALSE(t.select(d, PixelRect{90, 90, 150, 150}, l.CmdBuffer.Size + 10));
}

TEST_F(PassTriangleFrames, ATriangleMeetsAPixelOnlyIfItsBoxWidenedToWholePixelsHoldsIt) {
  ImDrawData& d = frame([](ImDrawList& dl) {
    dl.AddRectFilled(ImVec2(20, 20), ImVec2(40, 40), IM_COL32_WHITE);        // pixels 20..39
    dl.AddRectFilled(ImVec2(60.2f, 20), ImVec2(70.2f, 40), IM_COL32_WHITE);  // may touch 60..70
  });
  ImDrawList& l = list(d);
  PassTriangles t;
  t.measure(d);
  EXPECT_FALSE(t.select(d, PixelRect{40, 0, 60, 100}, 0));  // between them
  EXPECT_TRUE(t.select(d, PixelRect{39, 0, 60, 100}, 0));   // the first square's last column
  EXPECT_EQ(drawn(l).size(), 6u);
  EXPECT_TRUE(t.select(d, PixelRect{70, 0, 80, 100}, 0));  // 70.2 reaches pixel 70's centre side
  EXPECT_EQ(drawn(l).size(), 6u);
  EXPECT_FALSE(t.select(d, PixelRect{71, 0, 80, 100}, 0));
}

TEST_F(PassTriangleFrames, ATriangleWithANonFiniteCornerIsKeptInEveryPass) {
  ImDrawData& d = frame([](ImDrawList& dl) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    dl.PrimReserve(3, 3);
    dl.PrimVtx(ImVec2(10, 10), ImVec2(0, 0), IM_COL32_WHITE);
    dl.PrimVtx(ImVec2(nan, 10), ImVec2(0, 0), IM_COL32_WHITE);
    dl.PrimVtx(ImVec2(10, 20), ImVec2(0, 0), IM_COL32_WHITE);
  });
  PassTriangles t;
  t.measure(d);
  EXPECT_TRUE(t.select(d, PixelRect{300, 200, 310, 210}, 0));
  EXPECT_EQ(drawn(list(d)).size(), 3u);
}

TEST_F(PassTriangleFrames, RestorePutsTheFramesOwnIndicesAndCommandsBack) {
  ImDrawData& d = frame([](ImDrawList& dl) {
    three_squares(dl);
    dl.PushClipRect(ImVec2(0, 180), ImVec2(400, 300));  // a command of its own
    dl.AddText(ImVec2(50, 200), IM_COL32_WHITE, "text");
    dl.PopClipRect();
  });
  ImDrawList& l = list(d);
  ASSERT_GE(l.CmdBuffer.Size, 2);
  const ImVector<ImDrawIdx> own_indices = l.IdxBuffer;
  const ImVector<ImDrawCmd> own_commands = l.CmdBuffer;
  PassTriangles t;
  t.measure(d);
  t.select(d, PixelRect{90, 90, 150, 150}, 0);
  t.select(d, PixelRect{0, 190, 400, 220}, 1);
  t.restore(d);
  ASSERT_EQ(l.IdxBuffer.Size, own_indices.Size);
  for (int i = 0; i < own_indices.Size; ++i) ASSERT_EQ(l.IdxBuffer[i], own_indices[i]) << i;
  ASSERT_EQ(l.CmdBuffer.Size, own_commands.Size);
  for (int i = 0; i < own_commands.Size; ++i) {
    EXPECT_EQ(l.CmdBuffer[i].IdxOffset, own_commands[i].IdxOffset);
    EXPECT_EQ(l.CmdBuffer[i].ElemCount, own_commands[i].ElemCount);
    EXPECT_EQ(l.CmdBuffer[i].ClipRect.x, own_commands[i].ClipRect.x);
    EXPECT_EQ(l.CmdBuffer[i].ClipRect.z, own_commands[i].ClipRect.z);
  }
}

}  // namespace

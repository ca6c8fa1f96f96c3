// The window's frame kept between frames (ui/studio/retained_frame.hpp): with a learner running,
// the mouse moving over widgets and a click that changes the layout, every frame drawn only
// where it changed equals the same frame drawn whole, pixel for pixel.
#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "tests/studio/headless_app.hpp"
#include "ui/export/image_compare.hpp"
#include "ui/studio/view_canvas.hpp"

using namespace es::studio;
using es::studio::testing::HeadlessApp;
using es::studio::testing::test_options;

namespace {

// Pixels of `a` unlike those of `b` in any byte (the golden images' comparison, with no tolerance).
long pixels_differing(const es::ui::Image& a, const es::ui::Image& b) {
  return es::ui::compare_images(a, b, es::ui::Tolerance{0, 0.0}).differing;
}

// 80 frames with a learner running, the mouse over widgets, clicks and a dragged slider, each
// compared byte for byte with the same frame drawn whole. Returns how many were redrawn in part
// (or not at all), how many drew a picture over nothing it hides (draw_passes.hpp) and how many
// copied a picture's texels instead of shading them (ViewCanvas::copy_source).
struct Shares {
  int partial = 0, none = 0, covered = 0, copied = 0;
};
// With `min_covered`, frames go on after the 80 (up to 20 s) until that many drew a picture over
// what it hides and that many copied one: a picture thread beside a loaded machine's other tests
// may be slow.
Shares every_frame_equals_it_drawn_whole(AppOptions o, int min_covered = 0) {
  o.start_paused = false;  // numbers, curves and pictures change while the test runs
  o.settings.show_frame_stats = true;
  o.settings.replay = true;
  HeadlessApp h(std::move(o));
  h.frame(3);
  const ImVec2 over[] = {h.at("beta"), h.at("pause"), h.at("step"), h.at("outcome"), h.at("scene")};
  // Text and a box over the scene's picture, drawn after it (as a tooltip is): where a picture
  // that arrived is copied, what lies over it must still be drawn there.
  const ImVec2 scene = over[4];
  h.set_overlay([scene] {
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    dl->AddRectFilled(ImVec2(scene.x - 40, scene.y - 12), ImVec2(scene.x + 40, scene.y + 12),
                      IM_COL32(20, 90, 160, 200));
    dl->AddText(ImVec2(scene.x - 34, scene.y - 8), IM_COL32_WHITE, "over it");
  });
  Shares s;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  for (int i = 0;
       i < 80 || (std::min(s.covered, s.copied) < min_covered && std::chrono::steady_clock::now() < deadline); ++i) {
    ImGuiIO& io = ImGui::GetIO();
    const ImVec2 p = over[(i / 8) % 5];
    io.MousePos = ImVec2(p.x + static_cast<float>(i % 8), p.y);
    // Clicks: pause (its label and the learner's state change), then step while paused.
    io.MouseDown[0] = i == 50 || i == 51 || i == 58 || i == 59;  // (then the replay goes on)
    if (i >= 64 && i < 76) {  // the beta slider's grab dragged: it leaves pixels where it was
      io.MousePos = ImVec2(over[0].x - 30 + 5 * static_cast<float>(i - 64), over[0].y);
      io.MouseDown[0] = i < 75;
    }
    h.frame();
    const double share = h.last_share();
    s.partial += share > 0 && share < 0.5;
    s.none += share == 0;
    s.covered += h.last_covered_share() > 0.05;
    s.copied += h.last_copied_share() > 0.05;
    const es::ui::Image kept = h.pixels(), whole = h.whole_redraw();
    EXPECT_EQ(kept.rgba.size(), whole.rgba.size());
    if (kept.rgba.size() != whole.rgba.size()) break;
    const long differ = pixels_differing(kept, whole);
    EXPECT_EQ(differ, 0) << "pixels differ in frame " << i << " (" << 100 * share << " % redrawn)";
    if (differ) break;
    // (The frame drawn whole samples the same textures: a picture uploaded in part is checked
    // against the picture itself.)
    EXPECT_TRUE(ViewCanvas::textures_hold_their_pictures()) << "frame " << i;
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
  }
  return s;
}

}  // namespace

// Each picture redrawn in place (no picture thread): those frames are drawn whole.
TEST(RetainedFrame, EveryFrameDrawnWhereItChangedEqualsItDrawnWhole) {
  const Shares s = every_frame_equals_it_drawn_whole(test_options("reacher", 20));
  // Not a test of whole frames only: many frames redrew a part of the window or nothing.
  EXPECT_GT(s.partial + s.none, 20);
  EXPECT_GT(s.partial, 5);
}

// As in the window: pictures drawn on a thread of their own arrive and are uploaded into their
// canvas's texture where they changed (picture_changes.hpp), under the same texture name, which
// the frame's damage must still see; and each is drawn over nothing it hides: copied where it
// shows its texels one to a pixel, with the overlay over the scene drawn after it.
TEST(RetainedFrame, WithAPictureThreadEveryFrameEqualsItDrawnWholeAndPicturesHideWhatIsUnder) {
  AppOptions o = test_options("reacher", 20);
  o.picture_context = es::studio::testing::headless_picture_context();
  const std::uint64_t partial_before = ViewCanvas::partial_uploads();
  const Shares s = every_frame_equals_it_drawn_whole(std::move(o), 4);
  EXPECT_GE(ViewCanvas::partial_uploads() - partial_before, 4u) << "no picture was uploaded in part";
  EXPECT_GT(s.partial, 5);
  EXPECT_GE(s.covered, 4);
  EXPECT_GE(s.copied, 4);
}

// The picture thread's pictures travel in the window's byte order (B, G, R, A: view_canvas.cpp):
// once they have arrived, the paused window, its pictures copied into it one texel to a pixel,
// equals the same window with every picture drawn in place, byte for byte. Fails with the bytes
// uploaded as R, G, B, A: the coloured parts of the pictures swap red and blue (488 pixels differ).
TEST(RetainedFrame, PicturesFromThePictureThreadShowTheColoursTheyWereDrawnIn) {
  const auto settled = [](AppOptions o, bool threaded) {
    HeadlessApp h(std::move(o));
    es::ui::Image last;
    int same = 0, copied = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    for (int i = 0; (i < 12 || same < 10) && std::chrono::steady_clock::now() < deadline; ++i) {
      h.frame();
      copied += h.last_copied_share() > 0.01;
      es::ui::Image now = h.pixels();
      const bool busy = h.state().outcomes_job.busy() || h.state().tradeoff_job.busy();
      same = now.rgba == last.rgba && !busy ? same + 1 : 0;
      last = std::move(now);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_EQ(same, 10) << "the window did not settle";
    if (threaded) {
      EXPECT_GE(copied, 1) << "no picture was copied into the window";
    }
    return last;
  };
  const es::ui::Image in_place = settled(test_options("reacher", 20), false);
  AppOptions o = test_options("reacher", 20);
  o.picture_context = es::studio::testing::headless_picture_context();
  const es::ui::Image threaded = settled(std::move(o), true);
  ASSERT_EQ(threaded.rgba.size(), in_place.rgba.size());
  EXPECT_EQ(pixels_differing(threaded, in_place), 0);
}

// Triangles and boxes at whole pixels are damage without a margin (frame_damage.cpp): with 60 of
// them moving, appearing and changing colour over the paused window, each frame drawn where it
// changed equals it drawn whole under the rasteriser in use. Fails with their boxes a pixel short.
TEST(RetainedFrame, ShapesAtWholePixelsRedrawnWithoutAMarginEqualTheFrameDrawnWhole) {
  HeadlessApp h(test_options("reacher", 20));
  h.frame(3);
  std::mt19937 rng(11);
  struct Shape {
    ImVec2 a, b, c;
    ImU32 colour;
    bool box;
  };
  const auto whole = [&](int lo, int hi) {
    return static_cast<float>(std::uniform_int_distribution<int>(lo, hi)(rng));
  };
  std::vector<Shape> shapes(60);
  const auto place = [&](Shape& s) {
    const float x = whole(0, 1270), y = whole(0, 710);
    s = {ImVec2(x, y), ImVec2(x + whole(-30, 30), y + whole(0, 30)), ImVec2(x + whole(1, 40), y + whole(-20, 20)),
         IM_COL32(whole(0, 255), whole(0, 255), whole(0, 255), whole(60, 255)), rng() % 3 == 0};
  };
  for (Shape& s : shapes) place(s);
  h.set_overlay([&] {
    ImDrawList* dl = ImGui::GetForegroundDrawList();
    const ImDrawListFlags flags = dl->Flags;
    dl->Flags &= ~ImDrawListFlags_AntiAliasedFill;  // no fringe: every corner a whole pixel
    for (const Shape& s : shapes) {
      if (s.box) {
        dl->AddRectFilled(s.a, ImVec2(s.a.x + std::abs(s.b.x - s.a.x) + 1, s.c.y > s.a.y ? s.c.y : s.a.y + 1),
                          s.colour);
      } else {
        dl->AddTriangleFilled(s.a, s.b, s.c, s.colour);
      }
    }
    dl->Flags = flags;
  });
  int partial = 0;
  for (int i = 0; i < 40; ++i) {
    for (int k = 0; k < 3; ++k) {
      Shape& s = shapes[rng() % shapes.size()];
      switch (rng() % 3) {
        case 0:
          place(s);
          break;
        case 1:
          s.colour ^= 0x00ffffffu;
          break;
        default:
          s.a.x += 1.0f, s.b.y -= 1.0f;
      }
    }
    h.frame();
    partial += h.last_share() > 0 && h.last_share() < 0.5;
    const es::ui::Image kept = h.pixels(), drawn_whole = h.whole_redraw();
    ASSERT_EQ(kept.rgba.size(), drawn_whole.rgba.size());
    ASSERT_EQ(pixels_differing(kept, drawn_whole), 0) << "pixels differ in frame " << i;
  }
  EXPECT_GT(partial, 30);  // redrawn in part: the test is of the damage, not of whole frames
}

// The panels take new snapshots at most every live_redraw_interval (App::frame), so numbers do
// not change in every frame; a snapshot answering a command is shown in the next frame.
TEST(ShownSnapshots, TheyWaitForTheIntervalButNotForTheAnswerToACommand) {
  AppOptions o = test_options("reacher", 20);
  o.start_paused = false;
  HeadlessApp h(std::move(o));
  h.frame(2);
  AppState& st = h.state();
  st.live_redraw_interval = 1e9;  // from now on only a command's answer refreshes them
  const auto shown = st.frame_snapshot;
  const int at = st.learners.active_snapshot()->iteration;
  ASSERT_TRUE(es::studio::testing::frames_until(h, [&] { return st.learners.active_snapshot()->iteration > at + 5; }));
  EXPECT_EQ(st.frame_snapshot, shown);  // the learner went on; the panels kept theirs
  st.learners.active().set_beta(123.0);
  // Waits without frames: the next frame must be the one that shows it.
  for (int i = 0; i < 3000 && st.learners.active().snapshot()->config.update.beta != 123.0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(st.learners.active().snapshot()->config.update.beta, 123.0);
  h.frame();
  EXPECT_EQ(st.frame_snapshot->config.update.beta, 123.0);
}

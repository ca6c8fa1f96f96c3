// At most one new picture a frame, canvases in turn (ui/studio/picture_turns.hpp): two canvases
// with a new picture every frame alternate, one that arrives beside a busy one waits a frame or
// two, and a canvas that stops being drawn while it waits does not hold up the others.
#include "ui/studio/picture_turns.hpp"

#include <gtest/gtest.h>

#include <map>
#include <vector>

using es::studio::PictureTurns;

namespace {

const int scene = 0, outcomes = 0, curves = 0;  // three canvases: only their addresses count

TEST(PictureTurns, OneNewPictureAFrameAndTwoBusyCanvasesAlternate) {
  PictureTurns turns;
  std::map<const void*, int> shown;
  for (int frame = 1; frame <= 20; ++frame) {
    int this_frame = 0;
    for (const void* c : {static_cast<const void*>(&scene), static_cast<const void*>(&outcomes)}) {
      if (turns.take_turn(c, frame)) ++shown[c], ++this_frame;
    }
    EXPECT_EQ(this_frame, 1) << "frame " << frame;
  }
  EXPECT_EQ(shown[&scene], 10);
  EXPECT_EQ(shown[&outcomes], 10);
}

// The scene (drawn first) has a new picture every frame, as its replay does; the outcomes and
// the curves (drawn after it) one each, in the same frame: each is shown within two frames, in
// the order they were refused, and the scene again after them.
TEST(PictureTurns, APictureBesideABusyCanvasWaitsItsTurnOnly) {
  PictureTurns turns;
  EXPECT_TRUE(turns.take_turn(&scene, 1));
  EXPECT_FALSE(turns.take_turn(&outcomes, 1));
  EXPECT_FALSE(turns.take_turn(&curves, 1));
  EXPECT_FALSE(turns.take_turn(&scene, 2));  // the outcomes' turn
  EXPECT_TRUE(turns.take_turn(&outcomes, 2));
  EXPECT_FALSE(turns.take_turn(&curves, 2));
  EXPECT_FALSE(turns.take_turn(&scene, 3));  // the curves' turn: the scene waits behind them
  EXPECT_TRUE(turns.take_turn(&curves, 3));
  EXPECT_TRUE(turns.take_turn(&scene, 4));
}

// The outcomes wait, then their panel is hidden (not drawn, so they stop asking): the curves are
// shown one frame later, not never; a canvas that is gone leaves the line.
TEST(PictureTurns, ACanvasNoLongerDrawnLosesItsTurn) {
  PictureTurns turns;
  EXPECT_TRUE(turns.take_turn(&scene, 1));
  EXPECT_FALSE(turns.take_turn(&outcomes, 1));
  EXPECT_FALSE(turns.take_turn(&curves, 2));  // the outcomes asked in frame 1: still theirs
  EXPECT_TRUE(turns.take_turn(&curves, 3));   // they did not ask in frame 2: gone from the line
  EXPECT_FALSE(turns.take_turn(&scene, 3));
  turns.forget(&scene);
  EXPECT_TRUE(turns.take_turn(&outcomes, 4));
}

}  // namespace

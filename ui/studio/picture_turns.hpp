#pragma once
// The window shows at most one new picture a frame. Under llvmpipe a new picture is uploaded,
// then copied or shaded over its whole rectangle, so two in one frame made that frame cost two
// pictures: in the idle learning window the scene's picture and the outcomes' or the curves'
// arrived together in one frame of five, 42% of the window redrawn against 22%, and those frames
// were its p95. A picture refused waits one frame or a few, shown from its last version
// meanwhile (ViewCanvas never waits for a picture either).
//
// The canvases refused wait in turn, so none starves while another has a new picture every
// frame (the scene's replay does). A canvas that was not drawn in the last frame (a hidden tab, a
// collapsed panel) loses its turn instead of holding up the others. UI thread only.
#include <deque>

namespace es::studio {

class PictureTurns {
 public:
  // `canvas` has a new picture to show in `frame` (ImGui's frame count, one call per canvas and
  // frame at most): whether it may show it now. If not, it waits in turn; it asks again in the
  // frames that draw it.
  bool take_turn(const void* canvas, int frame);
  // `canvas` is gone.
  void forget(const void* canvas);

 private:
  struct Waiting {
    const void* canvas;
    int asked_frame;  // the last frame it asked in
  };
  int shown_frame_ = -1;  // the last frame that showed a new picture
  std::deque<Waiting> waiting_;
};

}  // namespace es::studio

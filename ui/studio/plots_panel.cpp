#include "ui/studio/plots_panel.hpp"

#include <imgui.h>

#include <algorithm>

#include "ui/studio/snapshot_views.hpp"
#include "ui/studio/tradeoff_panel.hpp"
#include "ui/views/curves_view.hpp"

namespace es::studio {

namespace {

void curves_tab(AppState& st) {
  std::vector<std::shared_ptr<const Snapshot>> snaps;
  Key key;
  for (int k = 0; k < st.learners.size(); ++k) {
    snaps.push_back(st.shown_snapshot(k));
    key.add(snaps.back().get());
  }
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const int w = std::max(64, static_cast<int>(avail.x)), h = std::max(64, static_cast<int>(avail.y));
  const std::uint64_t view = Key().add(st.learners.size()).value();
  if (st.curves.due(view, key.value(), w, h, st.time, st.data_redraw_interval(), !st.data_redraw_done)) {
    // Built on the picture thread from the (immutable, shared) snapshots.
    st.curves.render_later(
        *st.debug_draw,
        [snaps, w, h] {
          ui::DrawList dl;
          ui::CurvesView::draw(dl, curves_data(snaps), ui::Rect{0, 0, static_cast<float>(w), static_cast<float>(h)});
          return dl;
        },
        w, h, view, key.value(), st.time);
    st.data_redraw_done |= st.curves.last_redraw_was_data();
  }
  st.curves.image();
}

}  // namespace

// The sweep's front is a tab here rather than a window of its own: ImGui 1.86 has no docking, so a
// sixth always-open window would take space from the five of the default layout, and the Plots
// panel is the widest of the lower row, wide enough for the controls beside the front. Both tabs
// are plots of learning results: the curves of the live learners, and the trade-off over a sweep.
void draw_plots_panel(AppState& st) {
  ImGui::Begin("Plots");
  if (ImGui::BeginTabBar("plots_tabs")) {
    if (ImGui::BeginTabItem("Curves")) {
      curves_tab(st);
      ImGui::EndTabItem();
    }
    const bool tradeoff_open =
        ImGui::BeginTabItem("Trade-off", nullptr, st.show_tradeoff_tab ? ImGuiTabItemFlags_SetSelected : 0);
    st.show_tradeoff_tab = false;
    if (tradeoff_open) {
      draw_tradeoff_section(st, *st.frame_snapshot);
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

}  // namespace es::studio

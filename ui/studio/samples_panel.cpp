#include "ui/studio/samples_panel.hpp"

#include <imgui.h>

#include <cstdio>

#include "ui/studio/skills_panel.hpp"

namespace es::studio {

namespace {

std::string outcome_text(const Snapshot& s, int i) {
  const Mat& o = s.last->outcomes;
  char buf[96];
  if (s.space.finite) {
    const int c = static_cast<int>(o(i, 0));
    return c >= 0 && c < s.space.classes() ? s.space.labels[static_cast<std::size_t>(c)] : std::to_string(c);
  }
  if (o.cols() == 1) {
    std::snprintf(buf, sizeof buf, "%.3f", o(i, 0));
  } else {
    std::snprintf(buf, sizeof buf, "(%.3f, %.3f)", o(i, 0), o(i, 1));
  }
  return buf;
}

void select_sample(AppState& st, int i) {
  if (st.selected_sample != i) st.replay_time = 0;
  st.selected_sample = i;
}

void samples_tab(AppState& st, const Snapshot& s) {
  if (!s.last) {
    ImGui::TextDisabled("no iteration yet");
    return;
  }
  const int n = static_cast<int>(s.last->rewards.size());
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersInnerV;
  if (!ImGui::BeginTable("samples", 3, flags)) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed, 28);
  ImGui::TableSetupColumn("reward", ImGuiTableColumnFlags_WidthFixed, 80);
  ImGui::TableSetupColumn(("outcome [" + s.outcome + "]").c_str());
  ImGui::TableHeadersRow();
  ImGuiListClipper clipper;
  clipper.Begin(n);
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      char id[16];
      std::snprintf(id, sizeof id, "%d", i);
      if (ImGui::Selectable(id, st.selected_sample == i, ImGuiSelectableFlags_SpanAllColumns)) select_sample(st, i);
      if (i == 0) st.remember("sample_row_0");
      ImGui::TableNextColumn();
      const bool valid =
          i < static_cast<int>(s.last->rollouts.size()) ? s.last->rollouts[static_cast<std::size_t>(i)].valid : true;
      ImGui::Text(valid ? "%.4g" : "%.4g !", s.last->rewards[i]);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(outcome_text(s, i).c_str());
    }
  }
  ImGui::EndTable();
}

void rank_tab(AppState& st, const Snapshot& s) {
  LearningSession& session = st.learners.active();
  const std::size_t events = s.feedback ? s.feedback->events().size() : 0;
  ImGui::SetNextItemWidth(90);
  ImGui::SliderInt("##k", &st.settings.rank_count, 5, 10, "%d samples");
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.last);
  if (ImGui::Button(st.rank.empty() ? "Pick diverse" : "Pick again")) st.rank.pick(s, st.settings.rank_count);
  st.remember("rank_pick");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::TextDisabled("%zu event%s", events, events == 1 ? "" : "s");
  ImGui::SameLine();
  ImGui::BeginDisabled(events == 0);
  if (ImGui::Button("Undo")) {
    session.undo_ranking();
    st.message("undid the last ranking event");
  }
  st.remember("rank_undo");
  ImGui::EndDisabled();
  if (st.rank.empty()) {
    ImGui::TextWrapped(
        "Pick a few outcome-diverse samples, put them in order (best first) by dragging, or mark the "
        "best and the worst, then confirm. alpha in Controls sets how much your rankings count.");
    return;
  }
  if (st.rank.iteration() != s.iteration) {
    ImGui::TextDisabled("from iteration %d (now %d)", st.rank.iteration(), s.iteration);
  }
  const auto& shown = st.rank.shown();
  const bool same_iteration = s.last && st.rank.iteration() == s.iteration;
  for (int p = 0; p < static_cast<int>(shown.size()); ++p) {
    ImGui::PushID(p);
    const int i = shown[static_cast<std::size_t>(p)];
    if (ImGui::SmallButton(st.rank.best() == p ? "[best]" : "best")) st.rank.mark_best(p);
    ImGui::SameLine();
    if (ImGui::SmallButton(st.rank.worst() == p ? "[worst]" : "worst")) st.rank.mark_worst(p);
    ImGui::SameLine();
    char label[160];
    if (same_iteration) {
      std::snprintf(label, sizeof label, "%d. #%d  R %.3g  %s", p + 1, i, s.last->rewards[i],
                    outcome_text(s, i).c_str());
    } else {
      std::snprintf(label, sizeof label, "%d. #%d", p + 1, i);
    }
    if (ImGui::Selectable(label, same_iteration && st.selected_sample == i) && same_iteration) select_sample(st, i);
    st.remember("rank_row_" + std::to_string(p));
    // Drag and drop: the payload is the row's position in the list.
    if (ImGui::BeginDragDropSource()) {
      ImGui::SetDragDropPayload("ES_RANK_ROW", &p, sizeof p);
      ImGui::Text("move %s", label);
      ImGui::EndDragDropSource();
    }
    if (ImGui::BeginDragDropTarget()) {
      if (const ImGuiPayload* payload = ImGui::AcceptDragDropPayload("ES_RANK_ROW")) {
        st.rank.move(*static_cast<const int*>(payload->Data), p);
      }
      ImGui::EndDragDropTarget();
    }
    ImGui::PopID();
  }
  if (ImGui::Button("Confirm order")) {
    session.add_ranking(st.rank.order_event());
    st.message("ranking of " + std::to_string(shown.size()) + " samples sent (iteration " +
               std::to_string(st.rank.iteration()) + ")");
    st.rank.clear();
  }
  st.remember("rank_confirm");
  ImGui::SameLine();
  const auto bw = st.rank.best_worst_event();
  ImGui::BeginDisabled(!bw);
  if (ImGui::Button("Confirm best/worst") && bw) {
    session.add_ranking(*bw);
    st.message("best/worst pair sent (iteration " + std::to_string(st.rank.iteration()) + ")");
    st.rank.clear();
  }
  st.remember("rank_confirm_bw");
  ImGui::EndDisabled();
}

}  // namespace

void draw_samples_panel(AppState& st) {
  const Snapshot& s = *st.frame_snapshot;
  ImGui::Begin("Samples");
  if (ImGui::BeginTabBar("samples_tabs")) {
    if (ImGui::BeginTabItem("Samples")) {
      samples_tab(st, s);
      ImGui::EndTabItem();
    }
    const bool rank_open = ImGui::BeginTabItem("Rank");
    st.remember("rank_tab");
    if (rank_open) {
      rank_tab(st, s);
      ImGui::EndTabItem();
    }
    const bool skills_open =
        ImGui::BeginTabItem("Skills", nullptr, st.show_skills_tab ? ImGuiTabItemFlags_SetSelected : 0);
    st.show_skills_tab = false;
    st.remember("skills_tab");
    if (skills_open) {
      ImGui::PushItemWidth(110);
      draw_skills_section(st, s);
      ImGui::PopItemWidth();
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

}  // namespace es::studio

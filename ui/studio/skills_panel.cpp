#include "ui/studio/skills_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "engine/library/skill_library.hpp"
#include "engine/tasks/table_tennis/table_tennis_task.hpp"

namespace es::studio {
namespace {

std::string point_text(const Vec& v) {
  std::string s = "(";
  char buf[32];
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.3f", i ? ", " : "", v[i]);
    s += buf;
  }
  return s + ")";
}

void rally_controls(AppState& st, const Snapshot& s) {
  static const char* kChoosers[] = {"fixed", "random", "adaptive"};
  static const char* kOpponents[] = {"gaussian", "nn"};
  ImGui::Combo("chooser", &st.rally_chooser, kChoosers, 3);
  st.remember("rally_chooser");
  ImGui::Combo("opponent", &st.rally_opponent, kOpponents, 2);
  st.remember("rally_opponent");
  ImGui::InputInt("rallies", &st.rally_count, 50, 200);
  st.rally_count = std::clamp(st.rally_count, 1, 100000);
  ImGui::BeginDisabled(st.skills.playing() || st.skills.skills() == 0);
  if (ImGui::Button("Play rallies")) {
    RallySettings r;
    r.rallies = st.rally_count;
    r.seed = st.seed;
    r.chooser = chooser_from_name(kChoosers[st.rally_chooser]);
    r.opponent.model = opponent_model_from_name(kOpponents[st.rally_opponent]);
    if (st.skills.play(s, r)) {
      st.settings.tt_camera = TableTennisCamera::kRally;
      st.message("playing " + std::to_string(r.rallies) + " rallies (" + kChoosers[st.rally_chooser] + " against " +
                 kOpponents[st.rally_opponent] + ") with " + std::to_string(st.skills.skills()) + " skills");
    }
  }
  ImGui::EndDisabled();
  st.remember("play_rallies");
  if (st.skills.playing()) {
    ImGui::SameLine();
    ImGui::TextDisabled("simulating ...");
  }
  if (const auto& r = st.skills.rally()) {
    int won = 0, on_table = 0;
    const int n = std::min<int>(st.skills.revealed(), static_cast<int>(r->log.size()));
    for (int i = 0; i < n; ++i) {
      won += r->log[static_cast<std::size_t>(i)].won;
      on_table += r->log[static_cast<std::size_t>(i)].ball.on_table;
    }
    ImGui::Text("won %d of %d (on the table %d)", won, n, on_table);
    st.remember("rally_score");
  }
}

}  // namespace

void request_pick(AppState& st, const Snapshot& s, const Vec& target) {
  const int refine = st.pick_refine > 0 ? std::max(kMinSamplesForRefine, st.pick_refine) : 0;
  if (st.skills.skills() == 0) {
    st.message("no skills collected yet: run an iteration first", true);
  } else if (st.skills.pick(s, target, refine)) {
    st.show_skills_tab = true;
    char buf[160];
    std::snprintf(buf, sizeof buf, "picking the skill for outcome (%.3f, %.3f) from %d skills", target[0], target[1],
                  st.skills.skills());
    st.message(buf);
  }
}

bool scene_outcomes(const Snapshot& s) {
  return !s.space.finite && s.space.dim == 2 && s.space.unit == "m";
}

void update_skills(AppState& st, const Snapshot& s) {
  st.skills.collect(s);
  const std::string error = st.skills.poll(ImGui::GetIO().DeltaTime);
  if (!error.empty()) st.message(error, true);
  if (st.skills.picked() && st.skills.picked()->outcome_space != s.outcome) st.skills.clear_pick();
}

void draw_skills_section(AppState& st, const Snapshot& s) {
  if (s.space.finite) {
    ImGui::TextWrapped("Skills are picked by a continuous outcome; '%s' is finite.", s.outcome.c_str());
    return;
  }
  ImGui::Text("library: %d skills of the last %d iterations", st.skills.skills(), st.skills.iterations());
  st.remember("library_size");
  ImGui::SameLine();
  ImGui::BeginDisabled(st.skills.skills() == 0);
  if (ImGui::SmallButton("save")) {
    try {
      const std::filesystem::path p = std::filesystem::path(st.settings.output_dir) / "library.json";
      std::filesystem::create_directories(p.parent_path());
      write_library(p, *st.skills.library(s));
      st.message("wrote " + p.string() + " (try: empowered select --library " + p.string() + " --target ...)");
    } catch (const std::exception& e) {
      st.message(std::string("saving the library failed: ") + e.what(), true);
    }
  }
  ImGui::EndDisabled();
  ImGui::SliderInt("refine", &st.pick_refine, 0, 100, st.pick_refine ? "%d rollouts" : "off");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Rollouts of a local REPS search that improve the picked skill");
  ImGui::TextDisabled("click in Outcomes to pick a skill");
  if (st.skills.picking()) ImGui::TextDisabled("picking ...");
  if (const auto& p = st.skills.picked()) {
    const SelectionResult& r = p->result;
    ImGui::Text("asked %s", point_text(r.requested).c_str());
    ImGui::Text("got   %s: %.3f %s off", point_text(r.achieved).c_str(), r.distance, s.space.unit.c_str());
    st.remember("picked");
    if (!r.message.empty()) ImGui::TextWrapped("%s", r.message.c_str());
    if (ImGui::SmallButton("clear pick")) st.skills.clear_pick();
  }
  // Rallies need the table tennis task (engine/rally).
  if (dynamic_cast<const TableTennisTask*>(s.task.get())) rally_controls(st, s);
}

}  // namespace es::studio

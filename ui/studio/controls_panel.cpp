#include "ui/studio/controls_panel.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>

#include "engine/algorithms/algorithm_registry.hpp"
#include "engine/algorithms/policy_update.hpp"
#include "engine/tasks/task_registry.hpp"
#include "ui/studio/file_actions.hpp"
#include "ui/studio/kl_status.hpp"

namespace es::studio {

namespace {

const ImVec4 kWarningColor(0.75f, 0.45f, 0.0f, 1);

ImVec4 to_imgui(ui::Color c) {
  return ImVec4(c.r / 255.f, c.g / 255.f, c.b / 255.f, 1.f);
}

void help_marker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

void learner_section(AppState& st, const Snapshot& s) {
  LearningSession& session = st.learners.active();
  Requested& req = st.requested_for(session);
  req.settle(s);

  // Task: a different task rebuilds every learner.
  const auto& tasks = task_registry();
  if (ImGui::BeginCombo("task", s.config.task.c_str())) {
    for (const auto& t : tasks) {
      if (ImGui::Selectable(t.name.c_str(), t.name == s.config.task)) {
        if (t.name != s.config.task) {
          st.learners.set_task(t.name);
          st.requested.clear();
          st.rank.clear();
          st.selected_sample = 0;
          st.message("task: " + t.name);
        }
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", t.description.c_str());
    }
    ImGui::EndCombo();
  }
  st.remember("task");

  const std::string algorithm = req.algorithm.value_or(s.config.algorithm);
  if (ImGui::BeginCombo("algorithm", algorithm.c_str())) {
    for (const auto& name : policy_update_names()) {
      if (ImGui::Selectable(name.c_str(), name == algorithm) && name != algorithm) {
        session.set_algorithm(name);
        req.algorithm = name;
      }
    }
    ImGui::EndCombo();
  }

  // beta: logarithmic from 1 to 1e5 with 0 at the left end (ImGui maps v_min = 0 to the
  // smallest value the format shows, here 1, so the first pixel is beta = 0).
  float beta = static_cast<float>(req.beta.value_or(s.config.update.beta));
  ImGui::BeginDisabled(!find_algorithm(algorithm).uses_beta);
  if (ImGui::SliderFloat("\xce\xb2 (entropy)", &beta, 0.0f, 1e5f, "%.0f", ImGuiSliderFlags_Logarithmic)) {
    session.set_beta(beta);
    req.beta = static_cast<double>(beta);
  }
  st.remember("beta");
  ImGui::EndDisabled();
  help_marker(
      "Outcome-entropy trade-off of Empowered Skills, in the paper's units: the beta of --beta, the "
      "presets and Tables I and II (the task turns it into reward units).\n0 at the left end, then 1 .. 1e5 "
      "on a log scale. Applies from the next iteration.");

  float epsilon = static_cast<float>(req.epsilon.value_or(s.config.update.epsilon));
  if (ImGui::SliderFloat("\xce\xb5 (KL bound)", &epsilon, 0.05f, 5.0f, "%.2f", ImGuiSliderFlags_Logarithmic)) {
    session.set_epsilon(epsilon);
    req.epsilon = static_cast<double>(epsilon);
  }
  st.remember("epsilon");
  // Beside the bound: the realised KL of the last update, against the epsilon it was solved under
  // (the snapshot's, which a slider move changes only from the next iteration).
  const KlStatus kl =
      kl_status(s.history.empty() ? std::nullopt : std::optional<double>(s.history.back().kl), s.config.update.epsilon);
  if (kl.warn) ImGui::PushStyleColor(ImGuiCol_Text, kWarningColor);
  ImGui::TextUnformatted(kl.line.c_str());  // one line, warning or not (KlStatus::line)
  if (kl.warn) ImGui::PopStyleColor();
  st.remember("realised_kl");
  if (kl.warn && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", kl.warning.c_str());
  help_marker(
      "KL(new policy || old policy) of the last update. The dual bounds the sample weights' KL by epsilon; "
      "the Gaussian fitted to them (weighted ML, with fewer effective samples than parameters) can move "
      "farther. Its regularisation is the preset key wml_regularization.");

  float alpha = static_cast<float>(req.alpha.value_or(s.alpha));
  if (ImGui::SliderFloat("\xce\xb1 (feedback)", &alpha, 0.0f, 5.0f, "%.2f")) {
    session.set_alpha(alpha);
    req.alpha = static_cast<double>(alpha);
  }
  st.remember("alpha");
  help_marker(
      "Weight of the learned utility of your rankings, relative to the spread of the iteration's "
      "rewards: alpha times its standardised value times that spread is added to each sample's reward "
      "before the update (alpha = 1: your rankings count as much as the task's reward differences).");

  int samples = req.samples.value_or(s.config.samples);
  if (ImGui::SliderInt("samples", &samples, 10, 200)) {
    st.learners.set_samples(samples);
    for (int i = 0; i < st.learners.size(); ++i) st.requested_for(st.learners.at(i)).samples = samples;
  }
  st.remember("samples");

  // Outcome space: the task's list.
  const std::string outcome = req.outcome.value_or(s.outcome);
  if (s.task && ImGui::BeginCombo("outcome space", outcome.c_str())) {
    for (const auto& space : s.task->outcome_spaces()) {
      if (ImGui::Selectable(space.name.c_str(), space.name == outcome) && space.name != outcome) {
        st.learners.set_outcome(space.name);
        for (int i = 0; i < st.learners.size(); ++i) st.requested_for(st.learners.at(i)).outcome = space.name;
        st.rank.clear();
      }
      st.remember("outcome_item_" + space.name);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", space.description.c_str());
    }
    ImGui::EndCombo();
  }
  st.remember("outcome");
}

void run_section(AppState& st, const Snapshot& s) {
  if (ImGui::Button(st.paused ? "Resume" : "Pause", ImVec2(80, 0))) {
    st.paused = !st.paused;
    st.learners.set_paused(st.paused);
  }
  st.remember("pause");
  ImGui::SameLine();
  ImGui::BeginDisabled(!st.paused);
  if (ImGui::Button("Step", ImVec2(60, 0))) st.learners.step();
  st.remember("step");
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Reset", ImVec2(60, 0))) {
    st.learners.reset(st.seed);
    st.rank.clear();
    st.message("reset with seed " + std::to_string(st.seed));
  }
  st.remember("reset");
  int seed = static_cast<int>(st.seed);
  ImGui::SetNextItemWidth(100);
  if (ImGui::InputInt("seed", &seed) && seed >= 0) st.seed = static_cast<std::uint64_t>(seed);
  help_marker("Used by Reset: every learner restarts from the initial policy with this seed.");
  if (ImGui::SliderFloat("rate cap", &st.settings.rate_cap, 0.0f, 30.0f,
                         st.settings.rate_cap > 0 ? "%.1f it/s" : "off")) {
    st.learners.set_rate_limit(st.settings.rate_cap);
  }
  ImGui::Text("iteration %d%s", s.iteration, s.paused ? "  (paused)" : "");
  if (!s.history.empty()) {
    const IterationMetrics& m = s.history.back();
    ImGui::Text("reward %.4g   ESS %.1f", m.reward_mean, m.ess);
  }
}

void compare_section(AppState& st) {
  static int add_algorithm = 2;  // UI-only choice for the next learner
  static float add_beta = 1000.0f;
  for (int i = 0; i < st.learners.size(); ++i) {
    ImGui::PushID(i);
    const auto snap = st.shown_snapshot(i);
    ImGui::ColorButton("##c", to_imgui(st.learners.color(i)), ImGuiColorEditFlags_NoTooltip, ImVec2(14, 14));
    ImGui::SameLine();
    const std::string label = LearnerSet::label(snap->config) + "  (it " + std::to_string(snap->iteration) + ")";
    if (ImGui::RadioButton(label.c_str(), st.learners.active_index() == i)) st.learners.set_active(i);
    if (st.learners.size() > 1) {
      ImGui::SameLine(ImGui::GetContentRegionMax().x - 20);
      if (ImGui::SmallButton("x")) {
        st.learners.remove(i);
        ImGui::PopID();
        break;
      }
    }
    ImGui::PopID();
  }
  if (st.learners.size() < LearnerSet::kMaxLearners) {
    const auto& names = policy_update_names();
    ImGui::SetNextItemWidth(110);
    if (ImGui::BeginCombo("##alg", names[static_cast<std::size_t>(add_algorithm) % names.size()].c_str())) {
      for (std::size_t k = 0; k < names.size(); ++k) {
        if (ImGui::Selectable(names[k].c_str(), static_cast<int>(k) == add_algorithm))
          add_algorithm = static_cast<int>(k);
      }
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(80);
    ImGui::DragFloat("##beta", &add_beta, 10.0f, 0.0f, 1e5f, "\xce\xb2 %.0f");
    ImGui::SameLine();
    if (ImGui::Button("Add learner")) {
      st.learners.add(names[static_cast<std::size_t>(add_algorithm) % names.size()], add_beta);
      st.message("compare: " + std::to_string(st.learners.size()) + " learners, restarted with seed " +
                 std::to_string(st.seed));
    }
    st.remember("add_learner");
  }
}

void files_section(AppState& st) {
  ImGui::SetNextItemWidth(-100);
  ImGui::InputText("##session", &st.session_path);
  ImGui::SameLine();
  if (ImGui::Button("Save")) save_session(st);
  st.remember("save");
  ImGui::SameLine();
  if (ImGui::Button("Load")) load_session(st);
  st.remember("load");
  ImGui::SetNextItemWidth(-100);
  ImGui::InputText("##export", &st.export_dir);
  ImGui::SameLine();
  if (ImGui::Button("Export")) export_run(st);
  st.remember("export");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Writes a run directory for `empowered export` and `figures`");
  ImGui::TextUnformatted("screenshot:");
  ImGui::SameLine();
  if (ImGui::Button("viewport")) screenshot_viewport(st);
  st.remember("shot_viewport");
  ImGui::SameLine();
  if (ImGui::Button("window (F12)")) request_window_screenshot(st);
}

void log_section(AppState& st) {
  ImGui::BeginChild("log", ImVec2(0, 0), true);
  for (const LogLine& l : st.log) {
    if (l.error || l.warning) {
      ImGui::PushStyleColor(ImGuiCol_Text, l.error ? ImVec4(0.85f, 0.2f, 0.15f, 1) : kWarningColor);
      if (l.repeats > 1) {
        ImGui::TextWrapped("%s (\xc3\x97%d)", l.text.c_str(), l.repeats);
      } else {
        ImGui::TextWrapped("%s", l.text.c_str());
      }
      ImGui::PopStyleColor();
    } else {
      ImGui::TextWrapped("%s", l.text.c_str());
    }
  }
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) ImGui::SetScrollHereY(1.0f);
  ImGui::EndChild();
}

}  // namespace

void draw_controls_panel(AppState& st) {
  const Snapshot& s = *st.frame_snapshot;
  ImGui::Begin("Controls");
  ImGui::PushItemWidth(140);
  if (ImGui::CollapsingHeader("Learner", ImGuiTreeNodeFlags_DefaultOpen)) learner_section(st, s);
  if (ImGui::CollapsingHeader("Run", ImGuiTreeNodeFlags_DefaultOpen)) run_section(st, s);
  if (ImGui::CollapsingHeader("Compare", ImGuiTreeNodeFlags_DefaultOpen)) compare_section(st);
  if (ImGui::CollapsingHeader("Session and output", ImGuiTreeNodeFlags_DefaultOpen)) files_section(st);
  ImGui::PopItemWidth();
  if (st.settings.show_frame_stats) {
    // Last redraw cost of each picture: where frame time goes under a software renderer.
    ImGui::TextDisabled("frame %.1f ms", st.frame_ms);
    ImGui::TextDisabled("redraws: scene %.1f, outcomes %.1f, plots %.1f ms", st.redraw_ms[0], st.redraw_ms[1],
                        st.redraw_ms[2]);
  }
  log_section(st);
  ImGui::End();
}

}  // namespace es::studio

#include "ui/studio/tradeoff_panel.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>

#include "ui/draw/font.hpp"

namespace es::studio {
namespace {

std::string tooltip_text(const ui::FrontSetting& s) {
  char buf[512];
  std::string name = s.algorithm;
  if (s.beta) name += ", \u03b2 = " + ui::beta_text(*s.beta);
  if (!s.series.empty()) name += ", " + s.series;
  std::snprintf(buf, sizeof buf,
                "%s\nreward %.4g \u00b1 %.3g\noutcome entropy %.4g \u00b1 %.3g nats\noutcome area %.4g \u00b1 %.3g\n"
                "seeds done %d of %d%s\nclick: its samples in the Outcomes view",
                name.c_str(), s.reward.mean, s.reward.std, s.outcome_entropy.mean, s.outcome_entropy.std,
                s.outcome_area.mean, s.outcome_area.std, s.seeds_done, s.seeds,
                s.non_dominated ? "\nnon-dominated" : "");
  return buf;
}

void controls(AppState& st, const Snapshot& s) {
  TradeoffState& t = st.tradeoff;
  SweepRequest& r = st.sweep_request;
  const float w = ImGui::GetContentRegionAvail().x;
  ImGui::TextDisabled("new sweep from the live learner");
  ImGui::BeginDisabled(t.running());
  ImGui::SetNextItemWidth(w * 0.3f);
  ImGui::InputDouble("##beta_from", &r.beta_from, 0, 0, "%g");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(w * 0.3f);
  ImGui::InputDouble("\u03b2 from, to##beta_to", &r.beta_to, 0, 0, "%g");
  ImGui::SetNextItemWidth(w * 0.3f);
  ImGui::InputInt("betas##count", &r.beta_count, 0);
  r.beta_count = std::clamp(r.beta_count, 2, 50);
  ImGui::SameLine();
  ImGui::Checkbox("log", &r.log_scale);
  ImGui::SetNextItemWidth(w * 0.3f);
  ImGui::InputInt("seeds", &r.seeds, 0);
  r.seeds = std::clamp(r.seeds, 1, 20);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(w * 0.25f);
  ImGui::InputInt("iter.", &r.iterations, 0);
  r.iterations = std::clamp(r.iterations, 1, 1000);
  if (ImGui::Button("Start")) {
    try {
      const SweepPreset preset = sweep_preset(s.config, r);
      const auto dir = sweep_dir_for(st.settings.output_dir, preset);
      const std::string error = t.start(preset, dir);
      if (error.empty()) {
        st.sweep_open_path = dir.string();
        st.message("sweep started in " + dir.string() + " (REPS and " + std::to_string(r.beta_count) + " betas, " +
                   std::to_string(r.seeds) + " seeds)");
      } else {
        st.message("the sweep could not start: " + error, true);
      }
    } catch (const std::exception& e) {
      st.message(std::string("the sweep could not start: ") + e.what(), true);
    }
  }
  st.remember("tradeoff_start");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!t.running() || t.cancelling());
  if (ImGui::Button(t.cancelling() ? "Cancelling..." : "Cancel")) {
    t.cancel();
    st.message("the sweep stops after its current point");
  }
  st.remember("tradeoff_cancel");
  ImGui::EndDisabled();
  const int n = t.points(), done = t.done();
  char progress[64];
  std::snprintf(progress, sizeof progress, "%d / %d points", done, n);
  ImGui::ProgressBar(n > 0 ? static_cast<float>(done) / static_cast<float>(n) : 0.0f, ImVec2(-1, 0), progress);
  st.remember("tradeoff_progress");

  ImGui::TextDisabled("or open a sweep directory");
  ImGui::SetNextItemWidth(w - 50);
  ImGui::InputText("##sweep_dir", &st.sweep_open_path);
  ImGui::SameLine();
  ImGui::BeginDisabled(t.running() || st.sweep_open_path.empty());
  if (ImGui::Button("Open")) t.open(st.sweep_open_path);
  st.remember("tradeoff_open");
  ImGui::EndDisabled();

  if (t.loading()) ImGui::TextDisabled("loading the point's samples...");
  if (const auto& l = t.loaded()) {
    const ui::Color c = tradeoff_color();
    ImGui::ColorButton("##tradeoff_colour", ImVec4(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f),
                       ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
    ImGui::SameLine();
    if (ImGui::SmallButton("clear")) t.clear_loaded();
    st.remember("tradeoff_clear");
    ImGui::SameLine();
    ImGui::TextWrapped("%s", l->label.c_str());
  }
}

void picture(AppState& st) {
  TradeoffState& t = st.tradeoff;
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const int w = std::max(64, static_cast<int>(avail.x)), h = std::max(64, static_cast<int>(avail.y));
  const int ring = t.loaded() ? t.loaded()->setting : -1;
  const std::uint64_t view = Key().add(ring).value();
  if (st.tradeoff_job.finish(st.tradeoff_canvas, *st.debug_draw, st.time)) {
    t.markers = *st.tradeoff_markers;
    st.data_redraw_done = true;
  }
  if (!st.tradeoff_job.busy() && st.tradeoff_canvas.due(view, t.generation(), w, h, st.time, st.live_redraw_interval)) {
    auto markers = std::make_shared<std::vector<Eigen::Vector2f>>();
    st.tradeoff_markers = markers;
    std::optional<ui::FrontData> front = t.front();
    const bool opened = t.dir().has_value();
    st.tradeoff_job.start(
        [front = std::move(front), markers, ring, opened, w, h] {
          ui::DrawList dl;
          const ui::Rect panel{0, 0, static_cast<float>(w), static_cast<float>(h)};
          dl.begin_overlay(panel);
          dl.rect_filled(0, 0, panel.w, panel.h, ui::colors::kWhite);
          if (front && !front->settings.empty()) {
            // Without the paper's rows (fig_front has them): a small sweep of a few iterations is
            // far from the paper's 75-iteration numbers, and they would squash its points together.
            *markers = ui::draw_front_panel(dl, *front, panel, ring, false);
          } else {
            const char* text = !opened ? "no sweep: start one or open a directory"
                               : front ? "no point finished yet"
                                       : "reading the sweep...";
            ui::default_font().draw(dl, {panel.w / 2, panel.h / 2 - 8}, text,
                                    {.size = 14, .color = ui::Color::rgb(0x707070), .align_x = 0.5f});
          }
          return dl;
        },
        view, t.generation(), w, h);
  }
  if (!st.tradeoff_canvas.ready()) return;
  st.tradeoff_canvas.image();
  st.remember("tradeoff_front");
  t.hovered = -1;
  st.tradeoff_tooltip.clear();
  if (!ImGui::IsItemHovered() || !t.front()) return;
  const ImVec2 origin = ImGui::GetItemRectMin(), mouse = ImGui::GetIO().MousePos;
  const Eigen::Vector2f m(mouse.x - origin.x, mouse.y - origin.y);
  float best = 10.0f;  // pixels
  for (std::size_t i = 0; i < t.markers.size() && i < t.front()->settings.size(); ++i) {
    const float d = (t.markers[i] - m).norm();
    if (d < best) best = d, t.hovered = static_cast<int>(i);
  }
  if (t.hovered < 0) return;
  st.tradeoff_tooltip = tooltip_text(t.front()->settings[static_cast<std::size_t>(t.hovered)]);
  ImGui::SetTooltip("%s", st.tradeoff_tooltip.c_str());
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && t.load(t.hovered)) {
    const ui::FrontSetting& f = t.front()->settings[static_cast<std::size_t>(t.hovered)];
    st.message("loading the final samples of " + f.algorithm + (f.beta ? ", β = " + ui::beta_text(*f.beta) : "") +
               " (its first finished seed)");
  }
}

}  // namespace

ui::Color tradeoff_color() {
  return ui::Color::rgb(0x9467bd);
}

void update_tradeoff(AppState& st) {
  std::string note;
  const std::string error = st.tradeoff.poll(ImGui::GetIO().DeltaTime, &note);
  if (!error.empty()) st.message(error, true);
  if (!note.empty()) st.message(note);
}

void draw_tradeoff_section(AppState& st, const Snapshot& s) {
  // Controls on the left, the front on the right: the Plots panel is the widest of the lower row.
  const float left = std::min(280.0f, ImGui::GetContentRegionAvail().x * 0.45f);
  ImGui::BeginChild("tradeoff_controls", ImVec2(left, 0));
  controls(st, s);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("tradeoff_picture", ImVec2(0, 0));
  picture(st);
  ImGui::EndChild();
}

}  // namespace es::studio

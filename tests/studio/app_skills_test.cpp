// Skill libraries in the app (issue 14): the library collected from the live learner, a skill
// picked by clicking in the Outcomes view and replayed in the scene, and a table tennis match
// shown by the scene's rally camera; with goldens of both.
#include <gtest/gtest.h>

#include <iostream>

#include "engine/library/skill_library.hpp"
#include "tests/studio/headless_app.hpp"
#include "tests/ui/golden.hpp"

namespace es::studio::testing {
namespace {

void step_to(HeadlessApp& h, int iterations) {
  for (int i = 0; i < iterations; ++i) h.state().learners.step();
  ASSERT_TRUE(h.state().learners.active().wait_for_iteration(iterations, std::chrono::seconds(120)));
  // Frames until the window has seen each iteration's snapshot (the library collects from them).
  for (int i = 0; i < 200 && h.state().skills.iterations() < 1; ++i) h.frame();
}

TEST(AppSkills, ClickingAnOutcomePicksAndReplaysASkill) {
  AppOptions o = test_options("reacher", 30);
  o.config.algorithm = "empowered";
  o.config.update.beta = 1000;
  HeadlessApp h(std::move(o));
  step_to(h, 3);
  const auto s = h.state().learners.active_snapshot();
  ASSERT_GE(h.state().skills.skills(), 30);
  const auto library = h.state().skills.library(*s);
  ASSERT_TRUE(library);
  EXPECT_NO_THROW(validate_library(*library, "the app's library"));
  EXPECT_EQ(library->outcome_space, "middle-joint");

  // A click in the Outcomes view picks a skill and brings the Skills tab forward.
  h.settle();  // the Outcomes picture is there to be clicked
  h.click(h.at("outcomes"));
  ASSERT_TRUE(frames_until(
      h, [&] { return h.state().skills.picked().has_value(); }, 3000));
  const PickedSkill& p = *h.state().skills.picked();
  ASSERT_EQ(p.result.requested.size(), 2);
  EXPECT_TRUE(p.result.achieved.allFinite());
  EXPECT_NE(trace_as<ReacherTrace>(p.rollout), nullptr);
  // The rollout the scene replays is the one that was measured.
  const auto& trace = std::any_cast<const ReacherTrace&>(p.rollout.trace);
  EXPECT_FALSE(trace.joints.empty());
  h.frame(2);
  h.at("library_size");  // the tab is in front
  h.at("picked");
  expect_app_golden(h, "app_skill_pick");

  // A click in the workspace (drag tool, no obstacle there) asks for a middle joint there.
  h.state().skills.clear_pick();
  h.click(h.at("scene"));
  ASSERT_TRUE(frames_until(
      h, [&] { return h.state().skills.picked().has_value(); }, 3000));
  EXPECT_TRUE(h.state().skills.picked()->result.achieved.allFinite());
}

TEST(AppSkills, TableTennisRallyModeShowsTheMatch) {
  AppOptions o = test_options("table-tennis", 20);
  o.config.algorithm = "empowered";
  o.config.update.beta = 100;
  HeadlessApp h(std::move(o));
  step_to(h, 2);
  h.state().show_skills_tab = true;  // as a click on the tab does (ImGui keeps no tab rectangle to click)
  h.frame(2);
  h.state().rally_count = 60;
  h.state().skills.reveal_rate = 1e9;  // the whole match at once: a stable golden
  h.click(h.at("play_rallies"));
  const bool done = frames_until(
      h, [&] { return h.state().skills.rally().has_value(); }, 3000);
  for (const auto& l : h.state().log) std::cerr << "log: " << l.text << "\n";
  ASSERT_TRUE(done);
  EXPECT_EQ(h.state().settings.tt_camera, TableTennisCamera::kRally);
  const RallyResult& r = *h.state().skills.rally();
  EXPECT_EQ(r.log.size(), 60u);
  h.frame(2);
  EXPECT_EQ(h.state().skills.revealed(), 60);
  h.at("rally_score");
  expect_app_golden(h, "app_rally");
}

}  // namespace
}  // namespace es::studio::testing

// Headless ImGui frames under OSMesa with scripted mouse input reach the learning session:
// the beta slider, the outcome space picker, the rank view and the scene editor.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/studio/headless_app.hpp"

namespace es::studio::testing {
namespace {

TEST(AppInput, DraggingTheBetaSliderChangesTheSessionsBeta) {
  AppOptions o = test_options();
  o.config.algorithm = "empowered";
  HeadlessApp h(std::move(o));
  h.frame(3);
  ASSERT_EQ(h.state().learners.active_snapshot()->config.update.beta, 0.0);
  const auto r = h.app().widget("beta");
  ASSERT_TRUE(r);
  // From the left end (beta = 0) to 60 % of the slider: a logarithmic value in the thousands.
  // Every frame of the drag sends its beta, and a snapshot taken between two of them shows a value
  // from the way there (12, seen once in CI): wait for the end of the drag's range.
  h.drag(h.left_of("beta"), ImVec2(r->min.x + 0.6f * (r->max.x - r->min.x), r->center().y));
  ASSERT_TRUE(h.wait_for([](const Snapshot& s) { return s.config.update.beta > 100.0; }))
      << "beta " << h.state().learners.active_snapshot()->config.update.beta << " after the drag";
  h.frame(3);
  const double beta = h.state().learners.active_snapshot()->config.update.beta;
  EXPECT_GT(beta, 100.0);
  EXPECT_LT(beta, 1e5);
}

TEST(AppInput, PickingAnOutcomeSpaceSwitchesIt) {
  HeadlessApp h(test_options());
  h.frame(3);
  ASSERT_EQ(h.state().learners.active_snapshot()->outcome, "middle-joint");
  h.click(h.at("outcome"));
  h.frame(2);  // a popup is laid out on the frame after it appears
  ASSERT_TRUE(h.app().widget("outcome_item_end-effector")) << "the outcome combo did not open";
  const ImVec2 item = h.at("outcome_item_end-effector");
  h.click(item);

  ASSERT_TRUE(h.wait_for([](const Snapshot& s) { return s.outcome == "end-effector"; }));
  EXPECT_EQ(h.state().learners.active_snapshot()->space.name, "end-effector");
}

TEST(AppInput, AConfirmedRankingAddsOneEventAndUndoRemovesIt) {
  HeadlessApp h(test_options());
  h.state().learners.step();
  ASSERT_TRUE(h.state().learners.active().wait_for_iteration(1, std::chrono::seconds(60)));
  h.frame(2);
  h.click(h.at("rank_tab"));
  h.click(h.at("rank_pick"));
  ASSERT_FALSE(h.state().rank.empty());
  EXPECT_GE(h.state().rank.shown().size(), 5u);
  // Drag the last row onto the first: the order the event carries changes accordingly.
  const int last = h.state().rank.shown().back();
  const std::string last_row = "rank_row_" + std::to_string(h.state().rank.shown().size() - 1);
  h.drag(h.at(last_row), h.at("rank_row_0"), 12);
  EXPECT_EQ(h.state().rank.shown().front(), last);
  h.click(h.at("rank_confirm"));
  auto events = [](const Snapshot& s) { return s.feedback ? s.feedback->events().size() : std::size_t{0}; };
  ASSERT_TRUE(h.wait_for([&](const Snapshot& s) { return events(s) == 1; }));
  const RankingEvent& e = h.state().learners.active_snapshot()->feedback->events().front();
  EXPECT_EQ(e.kind, RankingEvent::Kind::kOrder);
  EXPECT_EQ(e.outcome_space, "middle-joint");
  h.click(h.at("rank_undo"));
  EXPECT_TRUE(h.wait_for([&](const Snapshot& s) { return events(s) == 0; }));
}

TEST(AppInput, ClickingTheSceneWithTheCircleToolAddsAnObstacle) {
  HeadlessApp h(test_options());
  h.state().learners.step();
  ASSERT_TRUE(h.state().learners.active().wait_for_iteration(1, std::chrono::seconds(60)));
  h.frame(2);
  h.click(h.at("tool_circle"));
  h.click(h.at("scene"));
  auto obstacles = [](const Snapshot& s) {
    return s.task->options().value("obstacles", nlohmann::json::array()).size();
  };
  ASSERT_TRUE(h.wait_for([&](const Snapshot& s) { return obstacles(s) == 1; }));
  // Drag it with the drag tool 40 px right and 20 px down, then delete it with a right click.
  auto center = [](const Snapshot& s) {
    const auto c = s.task->options()["obstacles"][0]["center"];
    return Eigen::Vector2d(c[0].get<double>(), c[1].get<double>());
  };
  const Eigen::Vector2d before = center(*h.state().learners.active_snapshot());
  h.click(h.at("tool_select"));
  const ImVec2 c = h.at("scene");
  h.drag(c, ImVec2(c.x + 40, c.y + 20));
  ASSERT_TRUE(h.wait_for([&](const Snapshot& s) { return !h.state().editor.dragging() && center(s) != before; }));
  // The session's obstacle moved right and down in world units, in the proportion of the drag
  // (the scene's camera keeps x and y at one scale), and the editor shows the session's obstacle.
  const Eigen::Vector2d moved = center(*h.state().learners.active_snapshot()) - before;
  EXPECT_GT(moved.x(), 0.05);
  EXPECT_LT(moved.y(), -0.025);
  EXPECT_NEAR(moved.x() / -moved.y(), 2.0, 0.2);
  EXPECT_NEAR(h.state().editor.obstacles()[0].center.x(), before.x() + moved.x(), 1e-9);
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2(c.x + 40, c.y + 20);
  h.frame();
  io.MouseDown[1] = true;
  h.frame();
  io.MouseDown[1] = false;
  h.frame();
  EXPECT_TRUE(h.wait_for([&](const Snapshot& s) { return obstacles(s) == 0; }));
}

TEST(AppInput, LoadingABrokenFileReportsItAndKeepsRunning) {
  HeadlessApp h(test_options());
  h.frame(2);
  const std::string bad = std::string(ES_TEST_OUTPUT_DIR) + "/broken_session.json";
  std::filesystem::create_directories(ES_TEST_OUTPUT_DIR);
  { std::ofstream(bad) << "{ \"not\": \"a session\""; }
  h.state().session_path = bad;
  h.click(h.at("load"));
  ASSERT_FALSE(h.state().log.empty());
  EXPECT_TRUE(h.state().log.back().error);
  EXPECT_NE(h.state().log.back().text.find("broken_session.json"), std::string::npos) << h.state().log.back().text;
  EXPECT_EQ(h.state().learners.size(), 1);
  h.frame(2);  // still drawing
}

}  // namespace
}  // namespace es::studio::testing

// The app's file buttons: save then load through the UI, export a run directory that the
// renderer's run loader reads, and the viewport screenshot.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/studio/headless_app.hpp"
#include "ui/data/run_data.hpp"
#include "ui/export/png.hpp"

namespace es::studio::testing {
namespace {

namespace fs = std::filesystem;

bool logged(HeadlessApp& h, const std::string& text, bool error) {
  for (int i = 0; i < 2000; ++i) {
    for (const auto& l : h.state().log) {
      if (l.error == error && l.text.find(text) != std::string::npos) return true;
    }
    h.frame();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

TEST(AppFiles, SaveThenLoadRestoresTheSession) {
  HeadlessApp h(test_options());
  h.state().learners.step();
  h.state().learners.step();
  ASSERT_TRUE(h.state().learners.active().wait_for_iteration(2, std::chrono::seconds(60)));
  h.frame(2);
  const fs::path file = fs::path(ES_TEST_OUTPUT_DIR) / "app_files" / "session.json";
  fs::remove(file);
  h.state().session_path = file.string();
  h.click(h.at("save"));
  ASSERT_TRUE(logged(h, "saved session to", false));
  ASSERT_TRUE(fs::exists(file));
  const auto before = h.state().learners.active_snapshot();
  h.click(h.at("load"));
  ASSERT_TRUE(logged(h, "loaded session from", false));
  const auto after = h.state().learners.active_snapshot();
  EXPECT_NE(before.get(), after.get());
  EXPECT_EQ(after->iteration, 2);
  EXPECT_EQ(after->config.to_json(), before->config.to_json());
  h.frame(3);  // and it keeps drawing
}

// gui --session FILE: the file is opened at start with the Load button's checks; a broken one is
// reported in the log and the app starts with its own learner.
TEST(AppFiles, ASessionGivenAtStartIsOpenedOrReported) {
  const fs::path file = fs::path(ES_TEST_OUTPUT_DIR) / "app_files" / "start_session.json";
  fs::create_directories(file.parent_path());
  {
    HeadlessApp h(test_options());
    h.state().learners.step();
    h.state().learners.step();
    ASSERT_TRUE(h.state().learners.active().wait_for_iteration(2, std::chrono::seconds(60)));
    h.frame(2);
    fs::remove(file);
    h.state().session_path = file.string();
    h.click(h.at("save"));
    ASSERT_TRUE(logged(h, "saved session to", false));
  }
  {  // one headless app at a time: each owns the ImGui context
    AppOptions o = test_options();
    o.session = file.string();
    HeadlessApp opened(std::move(o));
    EXPECT_TRUE(logged(opened, "loaded session from", false));
    EXPECT_EQ(opened.state().learners.active_snapshot()->iteration, 2);
    EXPECT_EQ(opened.state().session_path, file.string());
  }

  const fs::path broken = fs::path(ES_TEST_OUTPUT_DIR) / "app_files" / "start_broken.json";
  { std::ofstream(broken) << "{\"format\": \"empowered-skills-session\", \"version\": 1}"; }
  AppOptions b = test_options();
  b.session = broken.string();
  HeadlessApp fallback(std::move(b));
  EXPECT_TRUE(logged(fallback, "start_broken.json", true));
  EXPECT_EQ(fallback.state().learners.active_snapshot()->iteration, 0);  // its own, fresh learner
  fallback.frame(3);                                                     // and it keeps drawing
}

TEST(AppFiles, ExportWritesARunDirectoryTheViewsRead) {
  HeadlessApp h(test_options());
  h.state().learners.step();
  ASSERT_TRUE(h.state().learners.active().wait_for_iteration(1, std::chrono::seconds(60)));
  h.frame(2);
  const fs::path dir = fs::path(ES_TEST_OUTPUT_DIR) / "app_files" / "run";
  fs::remove_all(dir);
  h.state().export_dir = dir.string();
  h.click(h.at("export"));
  ASSERT_TRUE(logged(h, "exported run directory", false));
  const ui::RunData run = ui::load_run(dir);
  EXPECT_EQ(run.task, "reacher");
  ASSERT_EQ(run.trials.size(), 1u);
  EXPECT_EQ(run.trials[0].theta.rows(), 20);
}

TEST(AppFiles, ExportBeforeAnyIterationIsAClearError) {
  HeadlessApp h(test_options());
  h.frame(2);
  h.state().export_dir = (fs::path(ES_TEST_OUTPUT_DIR) / "app_files" / "empty_run").string();
  h.click(h.at("export"));
  EXPECT_TRUE(logged(h, "no iteration has completed", true));
}

TEST(AppFiles, ViewportScreenshotWritesAPng) {
  AppOptions o = test_options();
  o.settings.output_dir = (fs::path(ES_TEST_OUTPUT_DIR) / "app_files" / "shots").string();
  fs::remove_all(o.settings.output_dir);
  HeadlessApp h(std::move(o));
  h.frame(3);
  h.click(h.at("shot_viewport"));
  ASSERT_TRUE(logged(h, "viewport-0001.png", false));
  const ui::Image img = ui::read_png(fs::path(h.state().settings.output_dir) / "viewport-0001.png");
  const auto r = h.app().widget("scene");
  ASSERT_TRUE(r);
  EXPECT_EQ(img.width, static_cast<int>(r->max.x - r->min.x));
}

}  // namespace
}  // namespace es::studio::testing

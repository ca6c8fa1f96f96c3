// The app's route: Dear ImGui's OpenGL3 backend compiled against our glad loader renders a
// frame into the shared FrameTarget under OSMesa (Debian's prebuilt backend cannot).
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include "tests/ui/test_renderer.hpp"
#include "ui/gl/frame_target.hpp"
#include "ui/gl/gl.hpp"

namespace es::ui {
namespace {

TEST(ImGuiBackend, RendersHeadlessThroughTheSharedLoader) {
  testing::renderer();  // a current context with glad loaded
  IMGUI_CHECKVERSION();
  ImGuiContext* ctx = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(320, 200);
  ASSERT_TRUE(ImGui_ImplOpenGL3_Init("#version 330 core"));
  FrameTarget target(320, 200, 1);
  for (int frame = 0; frame < 2; ++frame) {  // the first frame builds the font texture
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(10, 10));
    ImGui::SetNextWindowSize(ImVec2(300, 180));
    ImGui::Begin("Empowered Skills");
    ImGui::Text("headless ImGui frame");
    ImGui::End();
    ImGui::Render();
    target.begin(0, 0, 0, 1);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  }
  target.resolve();
  const Image img = target.read_pixels();
  int lit = 0;
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) lit += img.rgba[i] + img.rgba[i + 1] + img.rgba[i + 2] > 30;
  EXPECT_GT(lit, 320 * 200 / 2);  // the window covers most of the frame
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(ctx);
}

}  // namespace
}  // namespace es::ui

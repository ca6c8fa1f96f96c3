#pragma once
// An ImGui context whose frames are built without GL (no backend): the font atlas is built in
// memory and named texture 1, the display 400 x 300, no imgui.ini. For tests of what the draw
// lists hold (frame_damage_test.cpp, draw_passes_test.cpp).
#include <imgui.h>

#include <cstdint>

namespace es::studio::testing {

class ImGuiWithoutGl {
 public:
  ImGuiWithoutGl() : ctx_(ImGui::CreateContext()) {
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(std::intptr_t{1}));
    io.DisplaySize = ImVec2(400, 300);
  }
  ~ImGuiWithoutGl() { ImGui::DestroyContext(ctx_); }
  ImGuiWithoutGl(const ImGuiWithoutGl&) = delete;
  ImGuiWithoutGl& operator=(const ImGuiWithoutGl&) = delete;

 private:
  ImGuiContext* ctx_;
};

}  // namespace es::studio::testing

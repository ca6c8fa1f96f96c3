#include "ui/studio/font_sampling.hpp"

#include <cstdint>

#include "ui/gl/gl.hpp"

namespace es::studio {

void sample_font(FontSampling sampling) {
  const auto texture = static_cast<GLuint>(reinterpret_cast<std::intptr_t>(ImGui::GetIO().Fonts->TexID));
  if (texture == 0) return;  // not made yet
  GLint bound = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  glBindTexture(GL_TEXTURE_2D, texture);
  const GLint filter = sampling == FontSampling::nearest ? GL_NEAREST : GL_LINEAR;
  // (Mesa returns early for a filter the texture already has.)
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(bound));
}

void sample_font_for_this_frame() {
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  sample_font(scale.x == 1.0f && scale.y == 1.0f ? FontSampling::nearest : FontSampling::linear);
}

}  // namespace es::studio

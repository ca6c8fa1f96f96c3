#pragma once
// GLSL sources from shaders/*.glsl, embedded at build time (ui/cmake/embed_shaders.cmake).
#include <string_view>
#include <vector>

namespace es::ui {

struct ShaderSource {
  std::string_view name;  // file name, e.g. "line.vert.glsl"
  std::string_view text;
};

const std::vector<ShaderSource>& shader_sources();
// Throws std::runtime_error if no shader of that name was embedded.
std::string_view shader_source(std::string_view name);

}  // namespace es::ui

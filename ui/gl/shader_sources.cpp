#include "ui/gl/shader_sources.hpp"

#include <stdexcept>
#include <string>

namespace es::ui {
std::string_view shader_source(std::string_view name) {
  for (const auto& s : shader_sources()) {
    if (s.name == name) return s.text;
  }
  throw std::runtime_error("no embedded shader named " + std::string(name));
}
}  // namespace es::ui

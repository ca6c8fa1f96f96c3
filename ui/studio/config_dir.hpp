#pragma once
// Where the app keeps its layout (imgui.ini): $XDG_CONFIG_HOME/empowered-skills, else
// $HOME/.config/empowered-skills. Created on demand; empty path if neither variable is set.
#include <filesystem>

namespace es::studio {
std::filesystem::path config_dir();
}  // namespace es::studio

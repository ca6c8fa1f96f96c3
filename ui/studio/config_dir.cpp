#include "ui/studio/config_dir.hpp"

#include <cstdlib>
#include <system_error>

namespace es::studio {

std::filesystem::path config_dir() {
  std::filesystem::path base;
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) {
    base = xdg;
  } else if (const char* home = std::getenv("HOME"); home && *home) {
    base = std::filesystem::path(home) / ".config";
  } else {
    return {};
  }
  const auto dir = base / "empowered-skills";
  std::error_code ec;  // a read-only home only costs the remembered layout
  std::filesystem::create_directories(dir, ec);
  return ec ? std::filesystem::path() : dir;
}

}  // namespace es::studio

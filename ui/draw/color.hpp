#pragma once
// Colours packed as RGBA8 (the vertex format) and the palettes the figures share.
#include <algorithm>
#include <cstdint>

namespace es::ui {

struct Color {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;

  static constexpr Color rgb(std::uint32_t hex, std::uint8_t alpha = 255) {
    return {static_cast<std::uint8_t>(hex >> 16), static_cast<std::uint8_t>(hex >> 8), static_cast<std::uint8_t>(hex),
            alpha};
  }
  static Color from_float(float r, float g, float b, float a = 1.0f) {
    auto c = [](float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
    return {c(r), c(g), c(b), c(a)};
  }
  constexpr Color with_alpha(std::uint8_t alpha) const { return {r, g, b, alpha}; }
  // Little-endian packing so that the bytes in memory are r, g, b, a.
  constexpr std::uint32_t packed() const {
    return static_cast<std::uint32_t>(r) | static_cast<std::uint32_t>(g) << 8 | static_cast<std::uint32_t>(b) << 16 |
           static_cast<std::uint32_t>(a) << 24;
  }
};

namespace colors {
inline constexpr Color kBlack = Color::rgb(0x000000);
inline constexpr Color kWhite = Color::rgb(0xffffff);
inline constexpr Color kText = Color::rgb(0x202020);
inline constexpr Color kGrid = Color::rgb(0xe4e4e4);
inline constexpr Color kAxis = Color::rgb(0x404040);
inline constexpr Color kTransparent = Color{0, 0, 0, 0};
}  // namespace colors

// Distinct colours for overlaid runs (matplotlib's "tab10").
Color series_color(int index);
// Perceptually uniform colour map for t in [0, 1] (viridis).
Color viridis(double t);

}  // namespace es::ui

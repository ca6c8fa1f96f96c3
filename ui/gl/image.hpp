#pragma once
// An RGBA8 image in memory, top row first (as PNG files and screens are).
#include <cstdint>
#include <vector>

namespace es::ui {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4

  std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const std::uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

// The same, its bytes in the order B, G, R, A: the order of a window's pixels under X11 (a
// TrueColor visual on a little-endian machine) and of the buffers Mesa gives such a window. The
// window's pictures travel in this order (ui/studio/view_canvas.cpp says why).
struct BgraImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> bgra;  // width * height * 4
};

// The same pixels in R, G, B, A order (for a PNG, a comparison).
Image to_rgba(BgraImage image);

}  // namespace es::ui

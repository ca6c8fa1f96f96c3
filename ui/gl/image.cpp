#include "ui/gl/image.hpp"

#include <utility>

namespace es::ui {

Image to_rgba(BgraImage image) {
  Image out;
  out.width = image.width;
  out.height = image.height;
  out.rgba = std::move(image.bgra);
  for (std::size_t p = 0; p + 3 < out.rgba.size(); p += 4) std::swap(out.rgba[p], out.rgba[p + 2]);
  return out;
}

}  // namespace es::ui

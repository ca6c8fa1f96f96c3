#pragma once
// OSMesa (llvmpipe) backend of HeadlessContext. OSMesa needs a client buffer to be current; a
// 1x1 one is enough because everything is drawn into framebuffer objects.
#include <memory>

#include "ui/headless/headless_context.hpp"

namespace es::ui {
std::unique_ptr<HeadlessContext> make_osmesa_context();
}  // namespace es::ui

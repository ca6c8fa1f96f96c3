#include "ui/headless/headless_context.hpp"

#include <stdexcept>

#include "ui/headless/osmesa_context.hpp"

namespace es::ui {
std::unique_ptr<HeadlessContext> make_headless_context(const std::string& backend) {
  if (backend == "osmesa") return make_osmesa_context();
  throw std::runtime_error("unknown headless GL backend '" + backend + "' (valid: osmesa)");
}
}  // namespace es::ui

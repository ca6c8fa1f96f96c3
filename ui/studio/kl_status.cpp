#include "ui/studio/kl_status.hpp"

#include <cmath>
#include <cstdio>

namespace es::studio {

KlStatus kl_status(std::optional<double> kl, double epsilon) {
  KlStatus s;
  char buf[160];
  if (!kl) {
    s.text = "realised KL: no update yet";
    s.line = s.text;
    return s;
  }
  if (!std::isfinite(*kl)) {
    s.text = "realised KL: not finite";
    s.warn = true;
    s.warning = "warning: the last update's KL is not finite";
    s.line = s.text;
    return s;
  }
  const double ratio = epsilon > 0 ? *kl / epsilon : 0.0;
  std::snprintf(buf, sizeof buf, "realised KL %.3g = %.3g \xce\xb5", *kl, ratio);
  s.text = buf;
  if (epsilon > 0 && *kl > kKlWarnFactor * epsilon) {
    s.warn = true;
    std::snprintf(buf, sizeof buf,
                  "warning: realised KL above %.0f \xce\xb5: the fitted policy moved far beyond the bound",
                  kKlWarnFactor);
    s.warning = buf;
  }
  s.line = s.text;
  if (s.warn) {
    std::snprintf(buf, sizeof buf, ", above %.0f \xce\xb5", kKlWarnFactor);
    s.line += buf;
  }
  return s;
}

}  // namespace es::studio

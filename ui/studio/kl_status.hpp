#pragma once
// The realised KL of the last update against the bound it was solved under. The dual bounds the
// sample weights' KL by epsilon, but the Gaussian fitted to them (Sec. II-E) can land far from
// the old policy; the controls panel shows how far, and warns past kWarnFactor epsilon.
#include <optional>
#include <string>

namespace es::studio {

struct KlStatus {
  std::string text;     // "realised KL 7.29 = 14.6 ε"
  std::string warning;  // empty unless kl > kWarnFactor * epsilon
  bool warn = false;
};

inline constexpr double kKlWarnFactor = 10.0;

// kl: KL(pi_new || pi_old) of the last update (nullopt before the first); epsilon: its bound.
KlStatus kl_status(std::optional<double> kl, double epsilon);

}  // namespace es::studio

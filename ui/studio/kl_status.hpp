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
  // What the controls panel shows, one line whether it warns or not ("realised KL 7.29 = 14.6 ε,
  // above 10 ε"; the warning in full on hover). As lines of its own the warning came and went
  // with each update near 10 ε (table tennis at its defaults hovers there), moving every widget
  // below it up and down under the user's mouse, and the window redrew that whole column.
  std::string line;
};

inline constexpr double kKlWarnFactor = 10.0;

// kl: KL(pi_new || pi_old) of the last update (nullopt before the first); epsilon: its bound.
KlStatus kl_status(std::optional<double> kl, double epsilon);

}  // namespace es::studio

#pragma once
#include "engine/algorithms/policy_update.hpp"
#include "engine/outcomes/outcome_grid.hpp"

namespace es {

// Empowered Skills (eqs. 5-7): w_i ~ exp((R_i + mu . phi(o_i)) / eta) with (eta, mu) minimising
// the dual of eq. 7, then weighted ML. Continuous outcome spaces use K RBF features drawn from
// the current outcomes and the midpoint rule over the integration domain; finite spaces use
// indicator features and a sum over the classes (Sec. II-B).
class EmpoweredUpdate final : public PolicyUpdate {
 public:
  std::string name() const override { return "empowered"; }
  Gaussian update(const UpdateInput& in, const UpdateSettings& s, UpdateReport& report) override;
  void reset() override { eta_ = -1; }
  nlohmann::json state() const override { return {{"eta", eta_}}; }
  void restore(const nlohmann::json& j) override { eta_ = j.value("eta", -1.0); }

  // The integration domain for these outcomes (see UpdateSettings::integration_domain).
  static OutcomeGrid integration_grid(const Mat& outcomes, const OutcomeSpace& space, const UpdateSettings& s);
  // Outcomes projected into the space's domain box: the outcome space is bounded, and a point
  // outside it is taken as the nearest point of its border.
  static Mat clamp_to_domain(const Mat& outcomes, const OutcomeSpace& space);

 private:
  double eta_ = -1;  // warm start (mu is not warm-started: the centres change every iteration)
};

}  // namespace es

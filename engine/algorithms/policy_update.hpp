#pragma once
// One interface for every policy update: samples, rewards and outcomes in; a new Gaussian and
// a report out. Implementations may keep state between iterations (warm starts, MORE's pool);
// reset() forgets it.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/core/rng.hpp"
#include "engine/outcomes/outcome_density.hpp"
#include "engine/policy/gaussian.hpp"
#include "engine/tasks/outcome_space.hpp"

namespace es {

// Closed choices of the update settings: an enumeration each, with one table of their names (the
// strings presets, sessions and run directories hold), read by name_of / parse_* below.
enum class WmlRegularization { kNone, kKlProjection, kContractionBound };
enum class IntegrationDomain { kFixed, kAdaptive };
const char* name_of(WmlRegularization r);  // "none", "kl-projection", "contraction-bound"
const char* name_of(IntegrationDomain d);  // "fixed", "adaptive"
// Throw InputError naming `key` and listing the valid names.
WmlRegularization parse_wml_regularization(const std::string& name, const std::string& key = "wml_regularization");
IntegrationDomain parse_integration_domain(const std::string& name, const std::string& key = "integration_domain");

struct UpdateSettings {
  double epsilon = 1.0;  // KL bound
  // Outcome-entropy trade-off (empowered) in the paper's units, the number a user types. The
  // objective is J + beta * beta_unit * H_O: beta_unit is the task's (reward units per unit of
  // beta, Task::beta_unit(), set by the Learner), so that the paper's betas mean on every task
  // what they mean in its tables. An update on its own (tests, benches) has beta_unit 1.
  double beta = 0.0;
  double beta_unit = 1.0;
  // beta in reward units: what enters the dual of eq. 7.
  double reward_beta() const { return beta * beta_unit; }
  // What keeps the weighted-ML estimate near the old policy (policy/kl_projection.hpp):
  // "none" (the plain Sec. II-E estimate), "kl-projection" (back along the line to the old
  // policy until KL <= epsilon) or "contraction-bound" (no direction shrinks faster than a
  // KL-epsilon update shrinking all alike).
  WmlRegularization wml_regularization = WmlRegularization::kNone;
  // Resolution of the search distribution, relative to the task's initial policy q0: every
  // weighted-ML estimate gets variance_floor * Sigma_q0 added to its covariance (when the update
  // is given q0, UpdateInput::initial), a standard deviation of 1e-6 of the initial one by
  // default. Computed exactly, the Sec. II-E estimate shrinks some directions by a factor ~20
  // per update for good; below this floor the samples stop being told apart by the simulators'
  // single-precision physics (identical outcomes: an outcome entropy of -inf after ~200 REPS
  // iterations at 1e-20 on the reacher, measured) and then by double round-off of the mean.
  double variance_floor = 1e-12;
  int features = 20;   // K RBF centres
  int cells_2d = 64;   // midpoint grid per axis, 2-D outcomes
  int cells_1d = 512;  // midpoint grid, 1-D outcomes
  // "fixed": the outcome space's whole domain box. "adaptive": the bounding box of the current
  // outcomes grown by `domain_margin` of its extent on each side, inside the domain box.
  IntegrationDomain integration_domain = IntegrationDomain::kAdaptive;
  double domain_margin = 1.0;
  // MORE
  int more_pool = 400;
  double more_gamma = 0.99;
  double more_h0 = -150.0;
  // The quadratic model (more_model.hpp): "subspace" (curvature in a learned more_model_dim-
  // dimensional subspace, linear term in all dimensions, Bayesian regression) or "full" (ridge
  // regression of all 1 + D + D(D+1)/2 coefficients with more_ridge; ill-posed when they
  // outnumber the pool, as for the reacher).
  std::string more_model = "subspace";
  int more_model_dim = 5;
  double more_ridge = 1e-4;
};

struct UpdateInput {
  const Gaussian& policy;
  const Mat& theta;     // N x D, one sample per row
  const Vec& rewards;   // N
  const Mat& outcomes;  // N x d; a finite space stores the class index in column 0
  const OutcomeSpace& space;
  Rng& rng;
  // The task's initial policy: the scale of UpdateSettings::variance_floor (null: no floor).
  const Gaussian* initial = nullptr;
};

// What an update did: its learned outcome density (the base: algorithm, beta, eta, mu, centres,
// bandwidths, domain, cells) and how the solve and the fit went.
struct UpdateReport : OutcomeDensity {
  double dual = 0.0;
  Vec weights;  // normalised
  double ess = 0.0;
  double kl = 0.0;             // KL(new || old) of the Gaussians
  double wml_kl = 0.0;         // KL(weighted-ML estimate || old), before the KL projection
  double step = 1.0;           // lambda of the KL projection (1: the estimate was kept)
  int missing_directions = 0;  // weighted-ML directions without weight, kept at the old variance
  double sample_kl = 0.0;      // KL(w || uniform) on the samples
  int dual_iterations = 0;
  double gradient_norm = 0.0;
  bool converged = true;
  double omega = 0.0, entropy_target = 0.0;  // MORE
  bool fallback = false;                     // an update fell back to a safer one
  std::vector<std::string> warnings;
};

class PolicyUpdate {
 public:
  virtual ~PolicyUpdate() = default;
  virtual std::string name() const = 0;
  virtual Gaussian update(const UpdateInput& in, const UpdateSettings& settings, UpdateReport& report) = 0;
  virtual void reset() {}
  // Warm-start state carried between iterations (eta, MORE's pool), for exact save and load.
  virtual nlohmann::json state() const { return nlohmann::json::object(); }
  virtual void restore(const nlohmann::json& /*state*/) {}
};

// "reps", "empowered" or "more"; throws InputError listing the valid names.
std::unique_ptr<PolicyUpdate> make_policy_update(const std::string& name);
const std::vector<std::string>& policy_update_names();

}  // namespace es

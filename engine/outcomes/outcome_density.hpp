#pragma once
// The learned outcome density of an update (eq. 7's solution): p(o) ~ exp(-mu^T phi(o) / beta),
// phi the RBF features (centres c_k, bandwidths h_k, rbf_features.hpp) over the integration
// domain's midpoint grid. One definition of the record for every place that carries it: the
// update's report (UpdateReport derives from it), session snapshots, run directories
// (summary.json's "last_update", samples.json's "update") and the Outcomes view. Its fields are
// listed once, in for_each_field: the JSON writer, the strict reader and the finiteness check
// all walk that list.
#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "engine/core/types.hpp"

namespace es {

struct OutcomeDensity {
  std::string algorithm;
  double beta = 0.0;  // the dual's beta, in reward units (UpdateSettings::reward_beta())
  double eta = 0.0;
  Mat centers;  // K x d RBF centres (empty for REPS, MORE and finite outcome spaces)
  Vec bandwidths;
  Vec mu;  // K feature multipliers (empty for REPS and MORE)
  Vec domain_lo, domain_hi;
  int cells = 0;  // grid cells per axis

  // The numeric fields as (JSON path, what a message calls it, member): "domain.lo" is the "lo"
  // of the "domain" object.
  template <class Density, class F>
  static void for_each_field(Density& d, F&& f) {
    f("beta", "the update's beta", d.beta);
    f("eta", "the update's eta", d.eta);
    f("centers", "an RBF centre", d.centers);
    f("bandwidths", "an RBF bandwidth", d.bandwidths);
    f("mu", "mu", d.mu);
    f("domain.lo", "the integration domain", d.domain_lo);
    f("domain.hi", "the integration domain", d.domain_hi);
  }
};

nlohmann::json to_json(const OutcomeDensity& d);
// Strict reader of an untrusted file's record for `dim`-dimensional outcomes: every number finite,
// K centres of `dim` columns, K positive bandwidths, K multipliers (or none), a domain of `dim`
// coordinates (or none); InputError naming `what` and the first thing wrong.
OutcomeDensity outcome_density_from_json(const nlohmann::json& j, const std::string& what, Eigen::Index dim);
// Finds the first number that is not finite: what it is ("mu", "an RBF centre", ...) and its
// value; false when all are finite.
bool first_non_finite_field(const OutcomeDensity& d, std::string& what, double& value);

}  // namespace es

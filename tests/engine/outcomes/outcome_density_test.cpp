// The learned outcome density's one record (engine/outcomes/outcome_density.hpp): what the
// writer writes the strict reader reads back, and a broken file is refused naming the field.
#include "engine/outcomes/outcome_density.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

#include "engine/algorithms/policy_update.hpp"
#include "engine/core/error.hpp"

namespace es {
namespace {

OutcomeDensity example() {
  OutcomeDensity d;
  d.algorithm = "empowered";
  d.beta = 10.0;
  d.eta = 3.5;
  d.centers = Mat{{0.1, 0.2}, {0.3, -0.4}, {1.5, 2.0}};
  d.bandwidths = Vec{{0.01, 0.02, 0.5}};
  d.mu = Vec{{-1.0, 0.25, 4.0}};
  d.domain_lo = Vec{{-1.0, -2.0}};
  d.domain_hi = Vec{{3.0, 4.0}};
  d.cells = 64;
  return d;
}

TEST(OutcomeDensity, WhatIsWrittenReadsBackExactly) {
  const OutcomeDensity d = example();
  // Through text, as a run directory holds it.
  const OutcomeDensity back = outcome_density_from_json(nlohmann::json::parse(to_json(d).dump()), "update", 2);
  EXPECT_EQ(back.algorithm, d.algorithm);
  EXPECT_EQ(back.beta, d.beta);
  EXPECT_EQ(back.eta, d.eta);
  EXPECT_EQ(back.centers, d.centers);
  EXPECT_EQ(back.bandwidths, d.bandwidths);
  EXPECT_EQ(back.mu, d.mu);
  EXPECT_EQ(back.domain_lo, d.domain_lo);
  EXPECT_EQ(back.domain_hi, d.domain_hi);
  EXPECT_EQ(back.cells, d.cells);
  // The JSON layout run directories have always had.
  const nlohmann::json j = to_json(d);
  EXPECT_TRUE(j.at("domain").at("lo").is_array());
  EXPECT_EQ(j.at("domain").at("cells"), 64);
}

TEST(OutcomeDensity, AnUpdateReportIsOne) {
  UpdateReport r;
  r.mu = Vec{{1.0}};
  r.dual = 5.0;  // not part of the record
  const nlohmann::json j = to_json(static_cast<const OutcomeDensity&>(r));
  EXPECT_FALSE(j.contains("dual"));
  EXPECT_EQ(j.at("mu").size(), 1u);
}

TEST(OutcomeDensity, BrokenRecordsAreRefusedNamingTheField) {
  auto refused = [](nlohmann::json j, const std::string& what, Eigen::Index dim = 2) {
    try {
      outcome_density_from_json(j, "update", dim);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted: " << j.dump();
  };
  const nlohmann::json good = to_json(example());
  nlohmann::json j = good;
  j["mu"][1] = "x";
  refused(j, "update.mu[1]");
  j = good;
  j["bandwidths"][0] = -1.0;
  refused(j, "bandwidths must be positive");
  j = good;
  j["bandwidths"].erase(0);
  refused(j, "update.bandwidths must have 3 entries");
  j = good;
  j["mu"].erase(0);
  refused(j, "update.mu must have 3 entries");
  j = good;
  j["domain"]["hi"] = {1.0};
  refused(j, "update.domain.hi must have 2 entries");
  j = good;
  j.erase("centers");
  refused(j, "no \"centers\"");
  j = good;
  j["domain"] = 3;
  refused(j, "update.domain must be a JSON object");
  j = good;
  j["beta"] = "ten";
  refused(j, "update.beta must be a finite number");
  refused(good, "columns for 3-dimensional outcomes", 3);
  refused(nlohmann::json::array(), "must be a JSON object");
}

TEST(OutcomeDensity, TheFirstNonFiniteNumberIsNamed) {
  OutcomeDensity d = example();
  std::string what;
  double x = 0;
  EXPECT_FALSE(first_non_finite_field(d, what, x));
  d.bandwidths[2] = std::numeric_limits<double>::infinity();
  d.domain_hi[0] = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(first_non_finite_field(d, what, x));
  EXPECT_EQ(what, "an RBF bandwidth");
  EXPECT_TRUE(std::isinf(x));
}

}  // namespace
}  // namespace es

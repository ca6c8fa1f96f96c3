// The fast eq. 7 solver against the solutions the dense solver recorded (tests/engine/data):
// same dual value to 1e-9 relative, same weights to 1e-9, the KL bound met, deterministic.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/algorithms/empowered_dual_reference.hpp"
#include "engine/algorithms/empowered_update.hpp"
#include "engine/core/matrix_product.hpp"

namespace es {
namespace {

Vec vec(const nlohmann::json& j) {
  Vec v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) v[static_cast<Eigen::Index>(i)] = j[i].get<double>();
  return v;
}

Mat mat(const nlohmann::json& j) {
  Mat m(static_cast<Eigen::Index>(j.size()), static_cast<Eigen::Index>(j.at(0).size()));
  for (std::size_t i = 0; i < j.size(); ++i) {
    for (std::size_t k = 0; k < j[i].size(); ++k) {
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = j[i][k].get<double>();
    }
  }
  return m;
}

// One recorded update, rebuilt exactly as EmpoweredUpdate::update built it.
struct Record {
  std::string name;
  int iteration = 0;
  Vec R;
  Mat phi;
  RbfFeatures features;
  OutcomeGrid grid;
  double epsilon = 0, beta = 0;
  double eta_previous = -1;  // the update's warm start
  double eta0 = 0;           // REPS' eta from it, as EmpoweredUpdate computes it
  // What the dense solver found.
  double dual = 0;
  Vec weights;
};

std::vector<Record> load_records() {
  std::ifstream in(std::string(ES_SOURCE_DIR) + "/tests/engine/data/dual_records.jsonl");
  EXPECT_TRUE(in.good());
  std::vector<Record> out;
  std::string line;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    Record r;
    r.name = j.at("setting").get<std::string>() + " iteration " + std::to_string(j.at("iteration").get<int>());
    r.iteration = j.at("iteration").get<int>();
    r.R = vec(j.at("reward"));
    r.grid = OutcomeGrid::make(vec(j.at("domain").at("lo")), vec(j.at("domain").at("hi")),
                               j.at("domain").at("cells").get<int>());
    Mat o = mat(j.at("outcome"));
    const Vec half = (r.grid.hi - r.grid.lo) / (2.0 * r.grid.cells_per_axis);
    for (Eigen::Index a = 0; a < o.cols(); ++a) {
      o.col(a) = o.col(a).cwiseMax(r.grid.lo[a] + half[a]).cwiseMin(r.grid.hi[a] - half[a]);
    }
    r.features = RbfFeatures(mat(j.at("centers")), vec(j.at("bandwidths")));
    r.phi = r.features.evaluate(o);
    r.epsilon = j.at("epsilon").get<double>();
    r.beta = j.at("beta").get<double>();
    r.eta_previous = j.at("eta_previous").get<double>();
    r.eta0 = solve_reps_eta(r.R, r.epsilon, r.eta_previous).eta;
    r.dual = j.at("dual").get<double>();
    r.weights = vec(j.at("weights"));
    EXPECT_TRUE(j.at("dual_converged").get<bool>()) << r.name;
    out.push_back(std::move(r));
  }
  EXPECT_EQ(out.size(), 20u);
  return out;
}

const std::vector<Record>& records() {
  static const std::vector<Record> r = load_records();
  return r;
}

TEST(DualRecords, TheReferenceSolverReproducesTheRecords) {
  // Proves the fixture and its reconstruction: the dense solver, kept verbatim, finds what it
  // recorded, to round-off. Not bit for bit: glibc picks its exp and log at run time for the CPU
  // (FMA or not), and on this machine's AMD EPYC the recorded weights differ by up to 3e-14 and
  // the values in the last digit from those written on the machine that made the records.
  for (const Record& r : records()) {
    if (r.iteration == 0) continue;  // 100+ Newton steps of the dense solver; covered below
    const ReferenceEmpoweredDual reference(r.R, r.phi, r.features.evaluate(r.grid.points), r.grid.log_cell_volume,
                                           r.epsilon, r.beta);
    const DualSolution s = reference.solve(reference.solve_reps_eta(r.eta_previous), Vec::Zero(r.phi.cols()));
    EXPECT_LE(std::abs(s.value - r.dual), 1e-12 * std::abs(r.dual)) << r.name;
    EXPECT_LE((s.weights - r.weights).cwiseAbs().maxCoeff(), 1e-12) << r.name;
  }
}

TEST(DualRecords, TheFastSolverFindsTheRecordedSolutions) {
  DualWorkspace fine, coarse;
  for (const Record& r : records()) {
    const DualSolution s = solve_on_grid(r.R, r.phi, r.features, r.grid, r.epsilon, r.beta, r.eta0, &fine, &coarse);
    EXPECT_TRUE(s.converged) << r.name;
    EXPECT_LT(s.gradient_norm, 1e-9) << r.name;
    EXPECT_NEAR(s.value, r.dual, 1e-9 * std::abs(r.dual)) << r.name;
    // On the KL bound: the weights' sample KL is epsilon.
    EXPECT_NEAR(s.sample_kl, r.epsilon, 1e-9) << r.name;
    const double dw = (s.weights - r.weights).cwiseAbs().maxCoeff();
    if (r.iteration > 0) {
      EXPECT_LT(dw, 1e-9) << r.name;
    } else {
      // The first update's dual is nearly degenerate (mu / beta runs to 1e7-1e8: the density
      // is almost a point mass), and there the recorded solve, stopped at a gradient of 6e-10
      // to 1e-9, pins the weights only to ~2e-6; both solutions meet the tolerance.
      EXPECT_LT(dw, 5e-6) << r.name;
    }
  }
}

TEST(DualRecords, TheFastSolverAgreesWithTheReferenceOnTheSameProblems) {
  for (const Record& r : records()) {
    if (r.iteration == 0) continue;
    const ReferenceEmpoweredDual reference(r.R, r.phi, r.features.evaluate(r.grid.points), r.grid.log_cell_volume,
                                           r.epsilon, r.beta);
    const DualSolution slow = reference.solve(reference.solve_reps_eta(r.eta_previous), Vec::Zero(r.phi.cols()));
    // The fast dual without the coarse start, and with it (what the update runs).
    const EmpoweredDual dual(r.R, r.phi, r.features.evaluate_on_grid(r.grid), r.grid.log_cell_volume, r.epsilon,
                             r.beta);
    const DualSolution plain = dual.solve(r.eta0, Vec::Zero(r.phi.cols()));
    const DualSolution fast = solve_on_grid(r.R, r.phi, r.features, r.grid, r.epsilon, r.beta, r.eta0);
    for (const DualSolution* s : {&plain, &fast}) {
      EXPECT_NEAR(s->value, slow.value, 1e-9 * std::abs(slow.value)) << r.name;
      EXPECT_LT((s->weights - slow.weights).cwiseAbs().maxCoeff(), 1e-9) << r.name;
      EXPECT_NEAR(s->eta, slow.eta, 1e-7 * slow.eta) << r.name;
    }
    // The dual value at the fast solution, evaluated by the reference's own code.
    EXPECT_NEAR(reference.value(fast.eta, fast.mu), fast.value, 1e-12 * std::abs(fast.value)) << r.name;
  }
}

TEST(DualRecords, SolvesAreDeterministicWithAndWithoutAWorkspace) {
  DualWorkspace fine, coarse;
  for (const Record& r : records()) {
    const DualSolution a = solve_on_grid(r.R, r.phi, r.features, r.grid, r.epsilon, r.beta, r.eta0, &fine, &coarse);
    const DualSolution b = solve_on_grid(r.R, r.phi, r.features, r.grid, r.epsilon, r.beta, r.eta0);
    EXPECT_EQ(a.value, b.value) << r.name;
    EXPECT_EQ(a.eta, b.eta) << r.name;
    EXPECT_EQ((a.mu - b.mu).cwiseAbs().maxCoeff(), 0.0) << r.name;
    EXPECT_EQ((a.weights - b.weights).cwiseAbs().maxCoeff(), 0.0) << r.name;
    EXPECT_EQ(a.iterations, b.iterations) << r.name;
  }
}

// The AVX2 product kernel (engine/core/matrix_product.hpp) must not move a number: every recorded
// update, solved with it and with every product Eigen's, gives the same bits, iterations and all.
TEST(DualRecords, TheAvx2ProductsGiveTheSameBitsAsEigens) {
  if (!cpu_has_avx2()) GTEST_SKIP() << "this CPU has no AVX2 (or the build targets it already)";
  struct RestoreAvx2 {
    ~RestoreAvx2() { allow_avx2_products(true); }
  } restore;
  for (const Record& r : records()) {
    allow_avx2_products(true);
    const DualSolution avx2 = solve_on_grid(r.R, r.phi, r.features, r.grid, r.epsilon, r.beta, r.eta0);
    allow_avx2_products(false);
    const DualSolution eigen = solve_on_grid(r.R, r.phi, r.features, r.grid, r.epsilon, r.beta, r.eta0);
    EXPECT_EQ(avx2.value, eigen.value) << r.name;
    EXPECT_EQ(avx2.eta, eigen.eta) << r.name;
    EXPECT_TRUE(avx2.mu == eigen.mu) << r.name;
    EXPECT_TRUE(avx2.weights == eigen.weights) << r.name;
    EXPECT_TRUE(avx2.grid_density == eigen.grid_density) << r.name;
    EXPECT_EQ(avx2.iterations, eigen.iterations) << r.name;
    EXPECT_EQ(avx2.hessian_evaluations, eigen.hessian_evaluations) << r.name;
  }
}

}  // namespace
}  // namespace es

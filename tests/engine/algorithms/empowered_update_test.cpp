// The Empowered update around its dual: what it does with a solve that stopped short or failed,
// the bandwidth floor for coinciding outcomes, the grid features it integrates with.
#include "engine/algorithms/empowered_update.hpp"

#include <gtest/gtest.h>

#include "tests/engine/box_space.hpp"

namespace es {
namespace {

using testing::box_space;

DualSolution solution(bool converged, double gradient, double kl) {
  DualSolution s;
  s.converged = converged;
  s.gradient_norm = gradient;
  s.sample_kl = kl;
  return s;
}

TEST(EmpoweredUpdate, JudgesASolveByItsGradientAndItsKl) {
  std::string warning;
  EXPECT_EQ(judge_dual_solution(solution(true, 1e-12, 0.5), 0.5, warning), DualVerdict::use);
  EXPECT_TRUE(warning.empty());
  // Stopped short between the tolerance and 1e-4: used, and said.
  for (double g : {2e-8, 1e-6, 9e-5}) {
    EXPECT_EQ(judge_dual_solution(solution(false, g, 0.5), 0.5, warning), DualVerdict::use_with_warning) << g;
    EXPECT_NE(warning.find("stopped short"), std::string::npos) << warning;
  }
  // A gradient above 1e-4, a non-finite one, or a sample KL above epsilon: the REPS step.
  for (const DualSolution& s : {solution(false, 2e-4, 0.5), solution(false, std::nan(""), 0.5),
                                solution(false, 1e-6, 0.51), solution(false, 1e-6, std::nan(""))}) {
    EXPECT_EQ(judge_dual_solution(s, 0.5, warning), DualVerdict::fall_back_to_reps);
    EXPECT_NE(warning.find("REPS weights used"), std::string::npos) << warning;
  }
}

TEST(EmpoweredUpdate, CoincidingOutcomesGetFeaturesTheGridResolves) {
  // 30 of 50 outcomes on one point: a centre drawn among them has a median distance of 0. With
  // an absolute floor of 1e-18 that feature was a spike between cell centres, the dual
  // diverged and the iteration fell back to REPS; with the floor at a cell's size squared the
  // update converges on its KL bound.
  Rng rng(5);
  const Gaussian pi(Vec::Zero(3), Mat::Identity(3, 3));
  const Mat theta = pi.sample(rng, 50);
  Mat outcomes(50, 2);
  Vec R(50);
  for (int i = 0; i < 50; ++i) {
    outcomes.row(i) =
        i < 30 ? Eigen::RowVector2d(1.0, 2.0) : Eigen::RowVector2d(1.0 + 0.3 * rng.normal(), 2.0 + 0.2 * rng.normal());
    R[i] = -100 * std::abs(rng.normal());
  }
  const OutcomeSpace space = box_space();
  UpdateSettings s;
  s.epsilon = 0.5;
  s.beta = 10.0;
  EmpoweredUpdate update;
  UpdateInput in{pi, theta, R, outcomes, space, rng};
  UpdateReport report;
  update.update(in, s, report);
  const double cell = ((report.domain_hi - report.domain_lo) / report.cells).maxCoeff();
  EXPECT_NEAR(report.bandwidths.minCoeff(), cell * cell, 1e-12 * cell * cell);  // the floor was used
  EXPECT_FALSE(report.fallback) << (report.warnings.empty() ? "" : report.warnings.front());
  EXPECT_TRUE(report.converged);
  EXPECT_NEAR(report.sample_kl, 0.5, 1e-9);
}

TEST(EmpoweredUpdate, AConstantTaskRewardIsSolvedOnTheKlBound) {
  // Both reacher costs set to 0: every sample has the same reward and only beta * H_O drives
  // the update.
  Rng rng(7);
  const Gaussian pi(Vec::Zero(2), Mat::Identity(2, 2));
  const Mat theta = pi.sample(rng, 50);
  const Vec R = Vec::Zero(50);
  const OutcomeSpace space = box_space();
  for (double beta : {0.1, 10.0}) {
    UpdateSettings s;
    s.epsilon = 0.5;
    s.beta = beta;
    EmpoweredUpdate update;
    UpdateInput in{pi, theta, R, theta, space, rng};
    UpdateReport report;
    update.update(in, s, report);
    EXPECT_FALSE(report.fallback) << beta;
    EXPECT_TRUE(report.converged) << beta;
    EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
    EXPECT_NEAR(report.sample_kl, 0.5, 1e-9) << beta;
  }
}

TEST(OutcomeFeatures, GridFeaturesFactorPerAxisOnTwoDimensionalGrids) {
  const OutcomeGrid grid = OutcomeGrid::make((Vec(2) << -1.0, 0.5).finished(), (Vec(2) << 2.0, 1.5).finished(), 16);
  for (Eigen::Index a = 0; a < 2; ++a) {
    const Vec axis = grid.axis(a);
    for (Eigen::Index c = 0; c < grid.points.rows(); ++c) {
      const Eigen::Index i = a == 0 ? c % 16 : c / 16;
      ASSERT_EQ(grid.points(c, a), axis[i]);  // the same numbers, not just close
    }
  }
  const RbfFeatures f((Mat(3, 2) << 0.0, 1.0, 1.5, 0.7, -0.5, 1.4).finished(), (Vec(3) << 0.3, 0.05, 1.0).finished());
  const GridFeatures g = f.evaluate_on_grid(grid);
  ASSERT_TRUE(g.factored());
  EXPECT_EQ(g.cells(), 256);
  EXPECT_EQ(g.features(), 3);
  const Mat dense = f.evaluate(grid.points);
  EXPECT_LT((g.to_dense() - dense).cwiseAbs().maxCoeff(), 4 * std::numeric_limits<double>::epsilon());
  // 1-D grids keep the dense matrix.
  const OutcomeGrid line = OutcomeGrid::make(Vec::Constant(1, 0.0), Vec::Constant(1, 1.0), 8);
  const RbfFeatures f1((Mat(1, 1) << 0.4).finished(), Vec::Constant(1, 0.1));
  EXPECT_FALSE(f1.evaluate_on_grid(line).factored());
  EXPECT_EQ(f1.evaluate_on_grid(line).dense, f1.evaluate(line.points));
}

TEST(OutcomeFeatures, TheBandwidthFloorIsTheLongestCellEdgeSquared) {
  const OutcomeGrid grid = OutcomeGrid::make((Vec(2) << 0.0, 0.0).finished(), (Vec(2) << 6.4, 3.2).finished(), 64);
  EXPECT_DOUBLE_EQ(RbfFeatures::min_bandwidth(grid), 0.1 * 0.1);
  Rng rng(3);
  const Mat same = Mat::Constant(10, 2, 1.0);
  const RbfFeatures f = RbfFeatures::choose(same, 4, rng, RbfFeatures::min_bandwidth(grid));
  EXPECT_EQ(f.bandwidths(), Vec::Constant(4, RbfFeatures::min_bandwidth(grid)));
}

}  // namespace
}  // namespace es

// Skill selection (engine/library): the local regression recovers the parameters of a library
// whose outcomes are an affine function of them, the reach answers outside targets with the
// nearest reachable outcome, and the refining search improves a nonlinear case.
#include "engine/library/skill_selection.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.hpp"
#include "engine/core/rng.hpp"
#include "engine/library/outcome_reach.hpp"
#include "tests/engine/box_space.hpp"

namespace es {
namespace {

// o = A theta + b (+ curvature * theta_0^2 on the first coordinate), reward -|theta|^2.
class LinearTask final : public Task {
 public:
  LinearTask(Mat A, Vec b, double curvature = 0) : A_(std::move(A)), b_(std::move(b)), curvature_(curvature) {
    spaces_ = {testing::box_space(2, 100)};
  }
  std::string name() const override { return "linear"; }
  int parameter_dim() const override { return static_cast<int>(A_.cols()); }
  std::vector<std::string> parameter_names() const override { return {}; }
  Gaussian initial_policy() const override {
    return Gaussian(Vec::Zero(A_.cols()), Mat::Identity(A_.cols(), A_.cols()));
  }
  const std::vector<OutcomeSpace>& outcome_spaces() const override { return spaces_; }
  Rollout rollout(const Vec& theta, std::uint64_t, bool) const override {
    Rollout r;
    Vec o = A_ * theta + b_;
    o[0] += curvature_ * theta[0] * theta[0];
    r.outcomes = {o};
    r.reward = -theta.squaredNorm();
    return r;
  }
  nlohmann::json options() const override { return nlohmann::json::object(); }
  double beta_unit() const override { return 1; }

 private:
  Mat A_;
  Vec b_;
  double curvature_;
  std::vector<OutcomeSpace> spaces_;
};

struct Synthetic {
  Mat A, M;
  Vec b, theta0;
  SkillLibrary library;
};

// 200 skills theta = theta0 + M z (z in a 2-D square), their outcomes A theta + b: theta is an
// affine function of o over the library, theta(o) = theta0 + M (A M)^-1 (o - A theta0 - b).
Synthetic synthetic(double curvature = 0) {
  Synthetic s;
  const int D = 6;
  Rng rng(7);
  s.A = Mat(2, D);
  s.M = Mat(D, 2);
  for (int i = 0; i < s.A.size(); ++i) s.A.data()[i] = rng.normal();
  for (int i = 0; i < s.M.size(); ++i) s.M.data()[i] = rng.normal();
  s.b = Vec::Constant(2, 0.5);
  s.theta0 = rng.normal_vector(D);
  const int N = 200;
  s.library.theta.resize(N, D);
  s.library.outcome.resize(N, 2);
  s.library.reward.resize(N);
  for (int i = 0; i < N; ++i) {
    Vec z(2);
    z << 2 * rng.uniform() - 1, 2 * rng.uniform() - 1;
    const Vec theta = s.theta0 + s.M * z;
    Vec o = s.A * theta + s.b;
    o[0] += curvature * theta[0] * theta[0];
    s.library.theta.row(i) = theta.transpose();
    s.library.outcome.row(i) = o.transpose();
    s.library.reward[i] = -theta.squaredNorm();
    s.library.iteration.push_back(0);
  }
  s.library.outcome_space = "box";
  s.library.policy = Gaussian(s.theta0, Mat::Identity(D, D));
  return s;
}

TEST(SkillSelection, RecoversTheExactParametersOfAnAffineLibrary) {
  const Synthetic s = synthetic();
  const Mat AM_inv = (s.A * s.M).inverse();
  Rng rng(3);
  for (int k = 0; k < 20; ++k) {
    // Interior: z in [-0.5, 0.5]^2.
    Vec z(2);
    z << rng.uniform() - 0.5, rng.uniform() - 0.5;
    const Vec exact = s.theta0 + s.M * z;
    const Vec target = s.A * exact + s.b;
    const LocalEstimate est = estimate_parameters(s.library, target, 20);
    EXPECT_LT((est.theta - exact).norm(), 1e-8 * (1 + exact.norm())) << "target " << target.transpose();
    const Vec via_inverse = s.theta0 + s.M * AM_inv * (target - s.A * s.theta0 - s.b);
    EXPECT_LT((via_inverse - exact).norm(), 1e-9);
  }
}

TEST(SkillSelection, ReachesAnInteriorTargetWithOneRollout) {
  const Synthetic s = synthetic();
  auto task = std::make_shared<LinearTask>(s.A, s.b);
  const OutcomeReach reach(s.library.outcome);
  const Vec target = s.A * (s.theta0 + s.M * Vec::Constant(2, 0.2)) + s.b;
  const SelectionResult r = select_skill(task, s.library, reach, target, {});
  EXPECT_TRUE(r.inside);
  EXPECT_TRUE(r.message.empty());
  EXPECT_LT(r.distance, 1e-8);
  EXPECT_EQ(r.rollouts, 1);
}

TEST(SkillSelection, AnswersAnOutsideTargetWithTheNearestReachableOutcome) {
  const Synthetic s = synthetic();
  auto task = std::make_shared<LinearTask>(s.A, s.b);
  const OutcomeReach reach(s.library.outcome);
  const Vec far = reach.hi() + Vec::Constant(2, 50.0);
  const SelectionResult r = select_skill(task, s.library, reach, far, {});
  EXPECT_FALSE(r.inside);
  EXPECT_NE(r.message.find("outside the library's reach"), std::string::npos) << r.message;
  // The target used is on the hull, the nearest point of it to the request ...
  EXPECT_TRUE(reach.contains(r.target, 1e-9));
  for (Eigen::Index i = 0; i < s.library.outcome.rows(); ++i) {
    EXPECT_LE((r.target - far).norm(), (s.library.outcome.row(i).transpose() - far).norm() + 1e-9);
  }
  // ... and, the library being affine, the answer reaches it.
  EXPECT_LT((r.achieved - r.target).norm(), 1e-6);
  EXPECT_NEAR(r.distance, (r.target - far).norm(), 1e-6);
}

TEST(SkillSelection, RefinementImprovesANonlinearLibrary) {
  const Synthetic s = synthetic(0.5);
  auto task = std::make_shared<LinearTask>(s.A, s.b, 0.5);
  const OutcomeReach reach(s.library.outcome);
  Rng rng(11);
  double before = 0, after = 0;
  for (int k = 0; k < 10; ++k) {
    const Vec target = reach.sample(rng);
    SelectionSettings settings;
    settings.reward_weight = 0;
    settings.seed = static_cast<std::uint64_t>(k);
    const SelectionResult plain = select_skill(task, s.library, reach, target, settings);
    settings.refine = 50;
    const SelectionResult refined = select_skill(task, s.library, reach, target, settings);
    EXPECT_EQ(refined.rollouts, 51);
    EXPECT_LE(refined.distance, plain.distance + 1e-12);  // the estimate's rollout is among the candidates
    before += plain.distance;
    after += refined.distance;
  }
  EXPECT_GT(before, 0.0);
  EXPECT_LT(after, 0.5 * before) << "refinement should at least halve the mean distance";
}

TEST(SkillSelection, RejectsATargetOfTheWrongDimensionOrNaN) {
  const Synthetic s = synthetic();
  auto task = std::make_shared<LinearTask>(s.A, s.b);
  const OutcomeReach reach(s.library.outcome);
  EXPECT_THROW(select_skill(task, s.library, reach, Vec::Zero(3), {}), InputError);
  EXPECT_THROW(select_skill(task, s.library, reach, Vec::Constant(2, std::nan("")), {}), InputError);
  SelectionSettings bad;
  bad.refine = 2;
  EXPECT_THROW(select_skill(task, s.library, reach, Vec::Zero(2), bad), InputError);
}

TEST(OutcomeReach, SquareHullContainsProjectsAndSamples) {
  Mat o(5, 2);
  o << 0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5;
  const OutcomeReach reach(o);
  EXPECT_EQ(reach.vertices().size(), 4u);
  EXPECT_NEAR(reach.area(), 1.0, 1e-12);
  EXPECT_TRUE(reach.contains(Vec::Constant(2, 0.3)));
  EXPECT_FALSE(reach.contains(Vec::Constant(2, 1.3)));
  Vec p(2);
  p << 2.0, 0.5;
  EXPECT_LT((reach.nearest(p) - Vec(Eigen::Vector2d(1.0, 0.5))).norm(), 1e-12);
  p << -1.0, -2.0;
  EXPECT_LT((reach.nearest(p) - Vec::Zero(2)).norm(), 1e-12);
  Rng rng(1);
  for (int i = 0; i < 100; ++i) EXPECT_TRUE(reach.contains(reach.sample(rng), 1e-12));
}

TEST(OutcomeReach, DegenerateHullsAndOneDimension) {
  Mat same(3, 2);
  same << 1, 2, 1, 2, 1, 2;
  const OutcomeReach point(same);
  EXPECT_EQ(point.vertices().size(), 1u);
  EXPECT_LT((point.nearest(Vec::Zero(2)) - Vec(Eigen::Vector2d(1, 2))).norm(), 1e-12);
  Mat line(3, 2);
  line << 0, 0, 1, 1, 2, 2;
  const OutcomeReach segment(line);
  EXPECT_EQ(segment.vertices().size(), 2u);
  Vec p(2);
  p << 0, 2;
  EXPECT_LT((segment.nearest(p) - Vec::Constant(2, 1.0)).norm(), 1e-12);
  Mat x(3, 1);
  x << 0.5, -1, 2;
  const OutcomeReach interval(x);
  EXPECT_NEAR(interval.nearest(Vec::Constant(1, 5))[0], 2.0, 0);
  EXPECT_TRUE(interval.contains(Vec::Constant(1, 0)));
  EXPECT_THROW(OutcomeReach(Mat(0, 2)), InputError);
  EXPECT_THROW(OutcomeReach(Mat::Zero(3, 3)), InputError);
}

}  // namespace
}  // namespace es

// Human reranking: the utility fit, undo, and a simulated user steering the reacher.
#include <gtest/gtest.h>

#include "engine/core/error.hpp"
#include "engine/feedback/feedback_model.hpp"
#include "engine/learning/learner.hpp"
#include "engine/tasks/task_registry.hpp"

namespace es {
namespace {

OutcomeSpace unit_box() {
  OutcomeSpace s;
  s.name = "box";
  s.dim = 2;
  s.lo = Vec::Zero(2);
  s.hi = Vec::Ones(2);
  return s;
}

RankingEvent order_by_x(const Mat& outcomes) {
  RankingEvent e;
  e.outcome_space = "box";
  e.outcomes = outcomes;
  for (int i = 0; i < outcomes.rows(); ++i) e.order.push_back(i);
  std::sort(e.order.begin(), e.order.end(), [&](int a, int b) { return outcomes(a, 0) < outcomes(b, 0); });
  return e;  // smaller x is better
}

TEST(Feedback, FittedUtilityPrefersWhatTheUserRankedFirst) {
  FeedbackModel m(unit_box());
  Rng rng(1);
  for (int k = 0; k < 6; ++k) {
    Mat o(6, 2);
    for (int i = 0; i < 6; ++i) o.row(i) << rng.uniform(), rng.uniform();
    m.add(order_by_x(o));
  }
  m.fit();
  Mat probe(2, 2);
  probe << 0.1, 0.5, 0.9, 0.5;
  const Vec u = m.utility(probe);
  EXPECT_GT(u[0], u[1] + 0.5);
  // The fit is the maximum of the concave penalised likelihood: its finite-difference gradient
  // vanishes, and every perturbation of w lowers it (by about the quadratic term).
  const double best = m.log_likelihood();
  ASSERT_TRUE(std::isfinite(best));
  const Vec w = m.weights();
  ASSERT_GT(w.norm(), 0.1);
  const double h = 1e-5;
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    Vec plus = w, minus = w;
    plus[k] += h;
    minus[k] -= h;
    EXPECT_NEAR((m.log_likelihood_at(plus) - m.log_likelihood_at(minus)) / (2 * h), 0.0, 1e-5) << "w[" << k << "]";
  }
  Rng dir(3);
  for (int t = 0; t < 20; ++t) {
    const Vec d = dir.normal_vector(w.size()).normalized();
    EXPECT_LT(m.log_likelihood_at(w + 0.1 * d), best - 1e-4);
    EXPECT_LT(m.log_likelihood_at(w - 0.1 * d), best - 1e-4);
  }
  // And it is not the prior's maximum: the data moved w away from 0, to a higher likelihood.
  EXPECT_GT(best, m.log_likelihood_at(Vec::Zero(w.size())) + 1.0);
}

TEST(Feedback, UndoRestoresThePreviousFit) {
  FeedbackModel m(unit_box());
  Mat a(3, 2), b(3, 2);
  a << 0.1, 0.1, 0.5, 0.5, 0.9, 0.9;
  b << 0.2, 0.8, 0.8, 0.2, 0.5, 0.5;
  m.add(order_by_x(a));
  m.fit();
  const Vec w1 = m.weights();
  RankingEvent bw;
  bw.kind = RankingEvent::Kind::kBestWorst;
  bw.outcome_space = "box";
  bw.outcomes = b;
  bw.best = 1;
  bw.worst = 0;
  m.add(bw);
  m.fit();
  EXPECT_GT((m.weights() - w1).norm(), 1e-6);
  ASSERT_TRUE(m.undo());
  m.fit();
  EXPECT_EQ(m.weights(), w1);
  ASSERT_TRUE(m.undo());
  EXPECT_FALSE(m.undo());
  m.fit();
  EXPECT_EQ(m.weights().norm(), 0.0);
}

TEST(Feedback, RejectsEventsThatDoNotFit) {
  FeedbackModel m(unit_box());
  RankingEvent e = order_by_x(Mat::Random(4, 2).cwiseAbs());
  e.order[1] = e.order[0];
  EXPECT_THROW(m.add(e), InputError);
  RankingEvent other = order_by_x(Mat::Random(4, 2).cwiseAbs());
  other.outcome_space = "end-effector";
  EXPECT_THROW(m.add(other), InputError);
}

TEST(Feedback, DiverseSubsetSpreadsOverOutcomes) {
  Mat o(6, 2);
  o << 0, 0, 0.01, 0, 0, 0.01, 1, 1, 1, 0, 0, 1;
  Vec r = Vec::Zero(6);
  r[0] = 1;
  const auto s = FeedbackModel::diverse_subset(o, r, 4);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0], 0);  // the best sample first
  EXPECT_EQ(s[1], 3);  // then the farthest
  EXPECT_TRUE(std::find(s.begin(), s.end(), 4) != s.end() && std::find(s.begin(), s.end(), 5) != s.end());
}

// A simulated user who prefers middle joints low on the y axis reranks 6 diverse samples each
// iteration. Within 12 iterations (12 events) the learned outcome mean moves down, compared with
// the same run without feedback, and every update keeps the KL bound on its weights.
TEST(Feedback, RewardSpreadIsRobustAndDimensionless) {
  Vec r(5);
  r << 1, 2, 3, 4, 100;  // median 3, absolute deviations 2 1 0 1 97: MAD 1
  EXPECT_DOUBLE_EQ(reward_spread(r), 1.4826);
  EXPECT_DOUBLE_EQ(reward_spread(1000 * r), 1482.6);  // scales with the rewards
  Vec half(4);
  half << 5, 5, 5, 9;  // MAD 0: the standard deviation (sqrt(3))
  EXPECT_NEAR(reward_spread(half), std::sqrt(3.0), 1e-12);
  EXPECT_DOUBLE_EQ(reward_spread(Vec::Constant(6, -7.0)), 1.0);
}

TEST(Feedback, SimulatedUserMovesTheOutcomeMeanWithinTwelveIterations) {
  std::shared_ptr<const Task> task = make_task("reacher", nlohmann::json::object());
  UpdateSettings s;
  s.epsilon = 1.0;
  s.beta = 1000;  // the paper's units (the reacher's beta_unit converts it)
  auto run = [&](bool with_user) {
    Learner learner(task, "empowered", "middle-joint", 30, 5, 0);
    FeedbackModel model(learner.outcome_space());
    Mat last;
    for (int it = 0; it < 12; ++it) {
      const double alpha = with_user ? 1.0 : 0.0;  // the utility's spread equals the reward's
      IterationResult r = learner.step(s, nullptr, false, [&](const Mat& o, const OutcomeSpace&, const Vec& R) {
        return model.shape_rewards(R, o, alpha);
      });
      EXPECT_NEAR(r.report.sample_kl, s.epsilon, 1e-6);
      if (with_user) {
        const auto shown = FeedbackModel::diverse_subset(r.outcomes, r.rewards, 6);
        RankingEvent e;
        e.iteration = it;
        e.outcome_space = "middle-joint";
        e.outcomes.resize(6, 2);
        for (int i = 0; i < 6; ++i) e.outcomes.row(i) = r.outcomes.row(shown[i]);
        for (int i = 0; i < 6; ++i) e.order.push_back(i);
        std::sort(e.order.begin(), e.order.end(), [&](int a, int b) { return e.outcomes(a, 1) < e.outcomes(b, 1); });
        model.add(e);
        model.fit();
      }
      last = r.outcomes;
    }
    return Eigen::Vector2d(last.colwise().mean().transpose());
  };
  const Eigen::Vector2d free_mean = run(false), steered = run(true);
  EXPECT_LT(steered.y(), free_mean.y() - 0.1) << "free " << free_mean.transpose() << " steered " << steered.transpose();
}

}  // namespace
}  // namespace es

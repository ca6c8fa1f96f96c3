#include "engine/library/skill_selection.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/core/error.hpp"
#include "engine/core/json_options.hpp"
#include "engine/core/limits.hpp"
#include "engine/core/rng.hpp"
#include "engine/learning/learner.hpp"

namespace es {
namespace {

std::string point_text(const Vec& v) {
  std::string s = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_number(v[i]);
  return s + ")";
}

}  // namespace

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

LocalEstimate estimate_parameters(const SkillLibrary& library, const Vec& target, int neighbours) {
  const Mat& O = library.outcome;
  const Mat& Theta = library.theta;
  const Eigen::Index N = O.rows(), d = O.cols(), D = Theta.cols();
  if (N == 0) throw InputError("the skill library holds no skills");
  const Vec dist2 = (O.rowwise() - target.transpose()).rowwise().squaredNorm();
  // Bandwidth: the distance to the k-th nearest outcome, so that about k skills carry the fit
  // wherever the target is (dense or sparse parts of the library), never below a millionth of
  // the library's extent (all outcomes equal: every skill counts alike).
  std::vector<double> sorted(dist2.data(), dist2.data() + N);
  const auto k = static_cast<std::size_t>(std::clamp<Eigen::Index>(neighbours, 1, N) - 1);
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k), sorted.end());
  const double extent = (O.colwise().maxCoeff() - O.colwise().minCoeff()).norm();
  const double h = std::max(std::sqrt(sorted[k]), 1e-6 * std::max(extent, 1e-300));
  Vec w = (-0.5 * dist2.array() / (h * h)).exp();
  if (!(w.sum() > 0)) w.setOnes();  // every weight underflowed: the nearest dominate equally
  w /= w.sum();

  // Weighted least squares of theta on [1, o - target]: (X^T W X + ridge) beta = X^T W Theta.
  Mat X(N, d + 1);
  X.col(0).setOnes();
  X.rightCols(d) = O.rowwise() - target.transpose();
  const Mat XtW = X.transpose() * w.asDiagonal();
  Mat A = XtW * X;
  // Ridge on the slopes only, relative to the local spread of the outcomes: it decides the fit
  // where the neighbours do not span every outcome direction (collinear outcomes) and is
  // negligible (1e-9 of the weighted second moment) where they do.
  const double scale = A.bottomRightCorner(d, d).trace() / static_cast<double>(d);
  A.bottomRightCorner(d, d).diagonal().array() += 1e-9 * scale + 1e-300;
  const Mat beta = A.ldlt().solve(XtW * Theta);
  LocalEstimate est;
  est.theta = beta.row(0).transpose();
  const Mat residual = Theta - X * beta;
  est.local_cov = residual.transpose() * w.asDiagonal() * residual;
  est.local_cov = 0.5 * (est.local_cov + est.local_cov.transpose().eval());
  est.bandwidth = h;
  est.effective_neighbours = 1.0 / w.squaredNorm();
  (void)D;
  return est;
}

SelectionResult select_skill(const std::shared_ptr<const Task>& task, const SkillLibrary& library,
                             const OutcomeReach& reach, const Vec& target, const SelectionSettings& s) {
  const int space_index = task->outcome_index(library.outcome_space);
  const OutcomeSpace& space = task->outcome_spaces()[static_cast<std::size_t>(space_index)];
  if (target.size() != space.dim) {
    throw InputError("the target has " + std::to_string(target.size()) + " coordinate(s); outcome space '" +
                     space.name + "' has " + std::to_string(space.dim));
  }
  if (!target.allFinite()) throw InputError("the target " + point_text(target) + " is not finite");
  if (s.refine != 0 && (s.refine < kMinSamplesForRefine || s.refine > limits::kMaxRefineRollouts)) {
    throw InputError("refine must be 0 or in [" + std::to_string(kMinSamplesForRefine) + ", " +
                     std::to_string(limits::kMaxRefineRollouts) + "] (got " + std::to_string(s.refine) + ")");
  }
  SelectionResult res;
  res.requested = target;
  const double extent = std::max((reach.hi() - reach.lo()).norm(), 1e-12);
  res.inside = reach.contains(target, 1e-9 * extent);
  res.target = res.inside ? target : reach.nearest(target);
  if (!res.inside) {
    res.message = "the target " + point_text(target) + " is outside the library's reach; answering the nearest " +
                  "reachable outcome " + point_text(res.target) + ", " + format_number((res.target - target).norm()) +
                  " " + space.unit + " away";
  }
  const LocalEstimate est = estimate_parameters(library, res.target, s.neighbours);

  // R_sel's reward term: a penalty for rewards below the library's median, relative to the
  // median's magnitude and in units of the outcome domain's diagonal, so that it decides between
  // rollouts that reach the target about equally well but never buys distance with reward.
  std::vector<double> rewards(library.reward.data(), library.reward.data() + library.reward.size());
  const double median = quantile(rewards, 0.5);
  const double scale = std::max(std::abs(median), 1e-12);
  const double diagonal = (space.hi - space.lo).norm();
  auto objective = [&](const Vec& o, double reward) {
    return -(o - res.target).norm() - s.reward_weight * diagonal * std::max(0.0, (median - reward) / scale);
  };

  const Rollout first = task->rollout(est.theta, mix_seed(s.seed, 0), false);
  res.theta = est.theta;
  res.achieved = bounded_outcome(first.outcomes[static_cast<std::size_t>(space_index)], space);
  res.reward = first.reward;
  res.valid = first.valid;
  res.estimate_achieved = res.achieved;
  res.estimate_distance = (res.achieved - res.requested).norm();
  res.rollouts = 1;
  double best = first.valid ? objective(res.achieved, res.reward) : -std::numeric_limits<double>::infinity();

  if (s.refine > 0) {
    // Start: the library's local spread around the estimate, floored at a millionth of the
    // final policy's so that a library whose neighbours coincide still searches.
    Mat cov = est.local_cov;
    cov.diagonal() += 1e-6 * library.policy.cov().diagonal();
    auto start = Gaussian::make_repaired(est.theta, cov);
    if (!start) throw NumericalError("the local search's start covariance is not finite");
    Learner learner(task, "reps", library.outcome_space,
                    std::max(kMinSamplesForRefine, std::min(s.refine, s.refine_batch)), s.seed, 1);
    learner.set_policy(*start);
    UpdateSettings us;
    us.epsilon = s.epsilon;
    const RewardShaping shaping = [&](const Mat& outcomes, const OutcomeSpace&, const Vec& r) {
      Vec shaped(r.size());
      for (Eigen::Index i = 0; i < r.size(); ++i) shaped[i] = objective(outcomes.row(i).transpose(), r[i]);
      return shaped;
    };
    int left = s.refine;
    while (left > 0) {
      // Batches of refine_batch; a remainder too small for an iteration joins the last batch.
      int n = std::min(left, std::max(kMinSamplesForRefine, s.refine_batch));
      if (left - n > 0 && left - n < kMinSamplesForRefine) n = left;
      learner.set_samples(n);
      const IterationResult it = learner.step(us, nullptr, false, shaping);
      for (Eigen::Index i = 0; i < it.theta.rows(); ++i) {
        if (!it.rollouts[static_cast<std::size_t>(i)].valid) continue;
        const double value = it.shaped[i];
        if (value > best) {
          best = value;
          res.theta = it.theta.row(i).transpose();
          res.achieved = it.outcomes.row(i).transpose();
          res.reward = it.rewards[i];
          res.valid = true;
        }
      }
      res.rollouts += n;
      left -= n;
    }
  }
  res.distance = (res.achieved - res.requested).norm();
  return res;
}

std::vector<Vec> draw_targets(const std::string& kind, const OutcomeReach& reach, const OutcomeSpace& space, int count,
                              std::uint64_t seed) {
  if (count < 1 || count > limits::kMaxSelectTargets) {
    throw InputError("the target count must be in [1, " + std::to_string(limits::kMaxSelectTargets) + "] (got " +
                     std::to_string(count) + ")");
  }
  Rng rng(mix_seed(seed, 0x7a26e75));
  std::vector<Vec> targets;
  targets.reserve(static_cast<std::size_t>(count));
  if (kind == "hull") {
    for (int i = 0; i < count; ++i) targets.push_back(reach.sample(rng));
    return targets;
  }
  if (kind == "region") {
    Vec lo = space.lo, hi = space.hi;
    if (space.region_lo.size() == space.dim && space.region_hi.size() == space.dim &&
        (space.region_hi.array() > space.region_lo.array()).all()) {
      lo = space.region_lo;
      hi = space.region_hi;
    }
    for (int i = 0; i < count; ++i) {
      Vec t(space.dim);
      for (int k = 0; k < space.dim; ++k) t[k] = lo[k] + rng.uniform() * (hi[k] - lo[k]);
      targets.push_back(t);
    }
    return targets;
  }
  throw InputError("targets must be drawn from 'hull' or 'region' (got '" + kind + "')");
}

}  // namespace es

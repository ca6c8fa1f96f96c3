#include "engine/algorithms/empowered_dual.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/core/matrix_product.hpp"

namespace es {

double sample_kl(const Vec& w) {
  const auto N = static_cast<double>(w.size());
  double kl = 0;
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    if (w[i] > 0) kl += w[i] * std::log(N * w[i]);
  }
  return kl;
}

// g'(eta) = eps + log mean exp(r/eta) - E_w[r/eta] = eps - KL(w || uniform) rises monotonically
// from eps - log N (one sample takes all the weight) to eps (uniform weights), with
// g''(eta) = Var_w(r) / eta^3. Newton on g' inside a bracket that shrinks every step, falling
// back to bisection in log eta whenever Newton would leave it: robust at both ends, where the
// curvature vanishes, and a handful of steps in between.
RepsEta solve_reps_eta(const Vec& r, double epsilon, double eta0) {
  const double log_n = std::log(static_cast<double>(r.size()));
  const double r_max = r.maxCoeff();
  // The scale of what is solved: for Empowered that is R + mu.phi, whose spread can be all
  // mu.phi's (a constant task reward) or far below |R| (converged rewards of -1e4 within 1e-2).
  const double scale = std::max(r_max - r.minCoeff(), 1e-12 * (1.0 + r.cwiseAbs().maxCoeff()));
  const Vec rc = r.array() - r_max;  // <= 0: no cancellation between log-sum-exp and the mean
  Vec e(r.size());
  auto slope = [&](double eta, double* curvature) {
    e = (rc / eta).array().exp();
    const double s = e.sum();
    const double mean = e.dot(rc) / s;
    if (curvature) *curvature = (e.array() * (rc.array() - mean).square()).sum() / s / (eta * eta * eta);
    return epsilon + std::log(s) - log_n - mean / eta;
  };
  double lo = 1e-8 * scale, hi = 1e8 * scale;
  if (slope(lo, nullptr) >= 0) return {lo, true, false};  // KL bound inactive even for one-hot weights
  if (slope(hi, nullptr) <= 0) return {hi, false, false};
  double eta = (std::isfinite(eta0) && eta0 > lo && eta0 < hi) ? eta0 : std::sqrt(lo * hi);
  for (int i = 0; i < 200; ++i) {
    double curvature = 0;
    const double g = slope(eta, &curvature);
    if (std::abs(g) < 1e-13) break;
    (g < 0 ? lo : hi) = eta;
    if (hi / lo < 1 + 1e-14) break;
    const double newton = curvature > 0 ? eta - g / curvature : -1.0;
    eta = (newton > lo && newton < hi) ? newton : std::sqrt(lo * hi);
  }
  return {eta, true, true};
}

Mat* EmpoweredDual::buffer(int i) {
  Mat* own[] = {&pair_x_, &pair_y_, &work_a_, &work_b_, &work_t_, &work_g_, &grid_e_[0], &grid_e_[1]};
  return own[i];
}

EmpoweredDual::~EmpoweredDual() {
  if (!workspace_) return;
  for (int i = 0; i < 8; ++i) buffer(i)->swap(workspace_->buffers_[i]);
  workspace_->lent_ = false;
}

EmpoweredDual::EmpoweredDual(Vec R, Mat phi, GridFeatures grid, double log_cell_volume, double epsilon, double beta,
                             DualWorkspace* workspace)
    : R_(std::move(R)),
      phi_(std::move(phi)),
      grid_(std::move(grid)),
      log_cell_volume_(log_cell_volume),
      epsilon_(epsilon),
      beta_(beta) {
  if (R_.size() < 2) throw std::invalid_argument("EmpoweredDual: need at least two samples");
  if (phi_.rows() != R_.size() || grid_.features() != phi_.cols()) {
    throw std::invalid_argument("EmpoweredDual: feature sizes do not match");
  }
  if (phi_.cols() > 0 && !(beta_ > 0)) throw std::invalid_argument("EmpoweredDual: beta must be positive");
  if (!(epsilon_ > 0)) throw std::invalid_argument("EmpoweredDual: epsilon must be positive");
  if (!R_.allFinite()) throw std::invalid_argument("EmpoweredDual: rewards must be finite");
  const Eigen::Index K = phi_.cols();
  if (workspace && K > 0) {
    if (workspace->lent_) throw std::logic_error("EmpoweredDual: workspace already lent to another dual");
    workspace_ = workspace;
    workspace_->lent_ = true;
    for (int i = 0; i < 8; ++i) buffer(i)->swap(workspace_->buffers_[i]);
  }
  if (K > 0) {
    // At their largest, so that no product reallocates; same sizes as last time: no allocation.
    const Eigen::Index pairs = K * (K + 1) / 2;
    const Eigen::Index cells = grid_.cells();
    const Eigen::Index nx = grid_.factored() ? grid_.x.rows() : cells, ny = grid_.factored() ? grid_.y.rows() : 1;
    work_a_.resize(nx, K);
    work_b_.resize(nx, K);
    work_t_.resize(ny, grid_.factored() ? pairs : 0);
    work_g_.resize(cells, K);
    grid_e_[0].resize(nx, ny);
    grid_e_[1].resize(nx, ny);
  }
  if (grid_.factored() && K > 0) {
    // Cov_q's K(K+1)/2 entries sum_c q_c phi_k phi_l = sum_j Y_k(j) Y_l(j) sum_i E(i, j) X_k(i) X_l(i):
    // one (n_y x n_x) * (n_x x pairs) product per Hessian.
    const Eigen::Index pairs = K * (K + 1) / 2;
    pair_x_.resize(grid_.x.rows(), pairs);
    pair_y_.resize(grid_.y.rows(), pairs);
    Eigen::Index p = 0;
    for (Eigen::Index l = 0; l < K; ++l) {
      for (Eigen::Index k = l; k < K; ++k, ++p) {
        pair_x_.col(p) = grid_.x.col(k).cwiseProduct(grid_.x.col(l));
        pair_y_.col(p) = grid_.y.col(k).cwiseProduct(grid_.y.col(l));
      }
    }
  }
}

EmpoweredDual::EmpoweredDual(Vec R, double epsilon)
    : EmpoweredDual(R, Mat(R.size(), 0), Mat(1, 0), 0.0, epsilon, 1.0) {}

namespace {

// exp(x - max x) in place, with exact zeros below max - 50 (see GridSums); returns the sum.
double shifted_exp(Mat& x, double max) {
  constexpr double kNegligible = -50.0;
  // Counted in doubles (0 or 1, exact): a loop the compiler vectorises, where Eigen's count()
  // of a comparison is a compare and a branch per cell.
  const double threshold = max + kNegligible;
  double significant = 0;
  for (Eigen::Index c = 0; c < x.size(); ++c) significant += x.data()[c] > threshold ? 1.0 : 0.0;
  if (2 * significant > static_cast<double>(x.size())) {
    // Mostly significant: one pass over the whole grid. Eigen evaluates this expression cell by
    // cell with std::exp (the bool mask is not vectorisable); its packet exp, tried, was no
    // faster on SSE2, and would change the numbers.
    x = (x.array() - max).exp() * (x.array() > threshold).cast<double>();
  } else {
    // Concentrated: one exponential per significant cell only.
    for (Eigen::Index c = 0; c < x.size(); ++c) {
      const double v = x.data()[c] - max;
      x.data()[c] = v > kNegligible ? std::exp(v) : 0.0;
    }
  }
  return x.sum();
}

// [first, first + count) of the entries of v that are not zero (count 0 if none).
void nonzero_span(const std::vector<double>& v, Eigen::Index& first, Eigen::Index& count) {
  Eigen::Index lo = 0, hi = static_cast<Eigen::Index>(v.size());
  while (lo < hi && !v[lo]) ++lo;
  while (hi > lo && !v[hi - 1]) --hi;
  first = lo;
  count = hi - lo;
}

}  // namespace

void EmpoweredDual::grid_sums(const Vec& mu, GridSums& out) const {
  const Vec scaled = -mu / beta_;
  if (grid_.factored()) {
    work_a_.noalias() = grid_.x * scaled.asDiagonal();
    out.e.resize(grid_.x.rows(), grid_.y.rows());
    matrix_product(MatrixView::of(work_a_), MatrixView::of(grid_.y.transpose()), out.e);
  } else {
    out.e.resize(grid_.dense.rows(), 1);
    out.e.noalias() = grid_.dense * scaled;
  }
  const double m = out.e.maxCoeff();
  out.sum = shifted_exp(out.e, m);
  out.log_partition = m + std::log(out.sum);
  // Counted after the fact, so that gather() fills exactly this many rows whatever the
  // exponentials gave (a NaN at a diverging trial point counts as nonzero).
  // One pass for the count and both spans, in doubles as above (Eigen's count() and
  // rowwise().any() of a comparison walk the grid three times, a branch per cell).
  const Eigen::Index nx = out.e.rows(), ny = out.e.cols();
  nonzero_rows_.assign(static_cast<std::size_t>(nx), 0.0);
  nonzero_cols_.assign(static_cast<std::size_t>(ny), 0.0);
  double* rows = nonzero_rows_.data();
  double nonzero = 0;
  for (Eigen::Index j = 0; j < ny; ++j) {
    const double* col = out.e.data() + j * nx;
    double in_col = 0;
    for (Eigen::Index i = 0; i < nx; ++i) {
      const double nz = col[i] != 0.0 ? 1.0 : 0.0;
      in_col += nz;
      rows[i] = std::max(rows[i], nz);
    }
    nonzero_cols_[static_cast<std::size_t>(j)] = in_col;
    nonzero += in_col;
  }
  out.nonzero = static_cast<Eigen::Index>(nonzero);
  nonzero_span(nonzero_rows_, out.i0, out.ni);
  nonzero_span(nonzero_cols_, out.j0, out.nj);
}

void EmpoweredDual::gather(const GridSums& g, Eigen::Ref<Mat> phi, Vec& e) const {
  e.resize(g.nonzero);
  Eigen::Index n = 0;
  for (Eigen::Index j = g.j0; j < g.j0 + g.nj; ++j) {
    for (Eigen::Index i = g.i0; i < g.i0 + g.ni; ++i) {
      if (g.e(i, j) == 0.0) continue;
      e[n] = g.e(i, j);
      if (grid_.factored()) {
        phi.row(n) = grid_.x.row(i).cwiseProduct(grid_.y.row(j));
      } else {
        phi.row(n) = grid_.dense.row(i);
      }
      ++n;
    }
  }
}

Vec EmpoweredDual::grid_mean(const GridSums& g) const {
  if (sparse(g)) {
    Vec e;
    auto phi = work_g_.topRows(g.nonzero);
    gather(g, phi, e);
    return phi.transpose() * e / g.sum;
  }
  const auto e = g.e.block(g.i0, g.j0, g.ni, g.nj);
  if (grid_.factored()) {
    auto ey = work_b_.topRows(g.ni);
    matrix_product(MatrixView::of(e), MatrixView::of(grid_.y.middleRows(g.j0, g.nj)),
                   ey);  // (i, k): sum_j E(i, j) Y_k(j)
    return grid_.x.middleRows(g.i0, g.ni).cwiseProduct(ey).colwise().sum().transpose() / g.sum;
  }
  return grid_.dense.middleRows(g.i0, g.ni).transpose() * e.col(0) / g.sum;
}

Mat EmpoweredDual::grid_covariance(const GridSums& g, const Vec& mean) const {
  const Eigen::Index K = phi_.cols();
  Mat cov(K, K);
  if (sparse(g)) {
    Vec e;
    auto phi = work_g_.topRows(g.nonzero);
    gather(g, phi, e);
    phi = (e.array() / g.sum).sqrt().matrix().asDiagonal() * phi;
    cov.setZero();
    cov.selfadjointView<Eigen::Lower>().rankUpdate(phi.transpose());
    cov = cov.selfadjointView<Eigen::Lower>();
    cov.noalias() -= mean * mean.transpose();
    return cov;
  }
  const auto e = g.e.block(g.i0, g.j0, g.ni, g.nj);
  if (grid_.factored()) {
    // (j, p): sum_i E(i, j) X_k(i) X_l(i)
    auto t = work_t_.topRows(g.nj);
    matrix_product(MatrixView::of(e.transpose()), MatrixView::of(pair_x_.middleRows(g.i0, g.ni)), t);
    const Vec second = pair_y_.middleRows(g.j0, g.nj).cwiseProduct(t).colwise().sum().transpose() / g.sum;
    Eigen::Index p = 0;
    for (Eigen::Index l = 0; l < K; ++l) {
      for (Eigen::Index k = l; k < K; ++k, ++p) cov(k, l) = cov(l, k) = second[p] - mean[k] * mean[l];
    }
    return cov;
  }
  // sum_c q_c phi_c phi_c^T as a rank update of sqrt(q)-scaled rows, in a reused workspace: the
  // grid is thousands of rows and a fresh temporary per evaluation costs more than the arithmetic.
  auto scaled = work_g_.topRows(g.ni);
  scaled.noalias() = (e.col(0).array() / g.sum).sqrt().matrix().asDiagonal() * grid_.dense.middleRows(g.i0, g.ni);
  cov.setZero();
  cov.selfadjointView<Eigen::Lower>().rankUpdate(scaled.transpose());
  cov = cov.selfadjointView<Eigen::Lower>();
  cov.noalias() -= mean * mean.transpose();
  return cov;
}

DualEvaluation EmpoweredDual::sample_terms(double eta, const Vec& mu, bool with_hessian) const {
  const auto N = static_cast<double>(R_.size());
  const Eigen::Index K = phi_.cols();
  DualEvaluation ev;
  const Vec r = K ? Vec(R_ + phi_ * mu) : R_;
  const double r_max = r.maxCoeff();
  const Vec a = (r.array() - r_max) / eta;  // a_i - max a
  ev.weights = a.array().exp();
  const double s = ev.weights.sum();
  ev.weights /= s;
  const Vec& w = ev.weights;
  const double mean_a = w.dot(a);
  const double log_mean = std::log(s) - std::log(N);
  ev.value = eta * epsilon_ + r_max + eta * log_mean;
  ev.gradient = Vec::Zero(1 + K);
  ev.gradient[0] = epsilon_ + log_mean - mean_a;
  if (with_hessian) {
    ev.hessian = Mat::Zero(1 + K, 1 + K);
    const Vec ac = a.array() - mean_a;
    ev.hessian(0, 0) = w.dot(ac.cwiseAbs2()) / eta;
    if (K) {
      const Vec Ew = phi_.transpose() * w;
      const Mat pc = phi_.rowwise() - Ew.transpose();
      ev.hessian.bottomRightCorner(K, K).noalias() = pc.transpose() * w.asDiagonal() * pc / eta;
      const Vec cross = -(pc.transpose() * w.cwiseProduct(ac)) / eta;
      ev.hessian.block(1, 0, K, 1) = cross;
      ev.hessian.block(0, 1, 1, K) = cross.transpose();
    }
  }
  return ev;
}

DualEvaluation EmpoweredDual::combine(double eta, const Vec& mu, const GridSums& g, bool with_hessian,
                                      const Vec* known_mean) const {
  DualEvaluation ev = sample_terms(eta, mu, with_hessian);
  const Eigen::Index K = phi_.cols();
  if (!K) return ev;
  ev.value += beta_ * (g.log_partition + log_cell_volume_);
  ev.grid_mean = known_mean ? *known_mean : grid_mean(g);
  const Vec& Eq = ev.grid_mean;
  ev.gradient.tail(K) = phi_.transpose() * ev.weights - Eq;
  if (with_hessian) ev.hessian.bottomRightCorner(K, K) += grid_covariance(g, Eq) / beta_;
  return ev;
}

DualEvaluation EmpoweredDual::evaluate(double eta, const Vec& mu, bool with_hessian) const {
  GridSums g;
  if (phi_.cols()) grid_sums(mu, g);
  DualEvaluation ev = combine(eta, mu, g, with_hessian);
  if (phi_.cols()) ev.grid_density = g.e.reshaped() / g.sum;
  return ev;
}

double EmpoweredDual::value(double eta, const Vec& mu) const {
  double v = sample_terms(eta, mu, false).value;
  if (phi_.cols()) {
    GridSums g;
    grid_sums(mu, g);
    v += beta_ * (g.log_partition + log_cell_volume_);
  }
  return v;
}

double EmpoweredDual::solve_reps_eta(double eta0) const {
  return es::solve_reps_eta(R_, epsilon_, eta0).eta;
}

DualSolution EmpoweredDual::solve(double eta0, const Vec& mu0, double tolerance, int max_iterations) const {
  const Eigen::Index K = phi_.cols();
  DualSolution sol;
  if (K == 0) {
    const RepsEta reps = es::solve_reps_eta(R_, epsilon_, eta0);
    const DualEvaluation ev = evaluate(reps.eta, Vec(), false);
    sol.eta = reps.eta;
    sol.mu = Vec();
    sol.value = ev.value;
    sol.weights = ev.weights;
    sol.gradient_norm = std::abs(ev.gradient[0]);
    sol.converged = reps.on_bound;  // Newton/bisection to machine precision, or the bound is inactive
    sol.sample_kl = sample_kl(sol.weights);
    return sol;
  }
  // Profiled Newton: for every mu, eta is the exact minimiser of g(., mu) (a REPS problem on
  // the rewards R + mu.phi), and Newton runs on the convex function g~(mu) = min_eta g(eta, mu)
  // with gradient dg/dmu (envelope theorem) and Hessian
  //   d2g/dmu2 - d2g/dmu deta (d2g/deta2)^-1 d2g/deta dmu  (Schur complement).
  // A joint Newton step in (eta, mu) can overshoot into the region where the weights are one-hot
  // and the curvature in eta vanishes, and never come back; the profile stays on the KL bound.
  //
  // Where the time goes (reacher, K = 20, 64 x 64 cells): a Hessian costs three values (its grid
  // second moments are a 64 x 64 x 210 product), so a Hessian is kept while full steps cut the
  // gradient tenfold or more (the chord method: Newton's quadratic phase turns linear with a
  // small factor), and a step whose decrease beats its quadratic model is lengthened (the first
  // update's dual flattens out as mu runs off to 1e8, and Newton's steps then cover a constant
  // fraction of an ever longer way). Most of the steps from mu = 0 are saved by starting from a
  // coarser grid's solution (solve_on_grid in empowered_update.hpp).
  Vec mu = (mu0.size() == K) ? mu0 : Vec(Vec::Zero(K));
  RepsEta profile = es::solve_reps_eta(R_ + phi_ * mu, epsilon_, eta0);
  double eta = profile.eta;
  bool on_bound = profile.on_bound, active = profile.active;
  GridSums current, trial;
  current.e.swap(grid_e_[0]);  // the workspace's memory, given back below
  trial.e.swap(grid_e_[1]);
  grid_sums(mu, current);
  DualEvaluation ev = combine(eta, mu, current, false);
  double gnorm = ev.gradient.tail(K).lpNorm<Eigen::Infinity>();

  // g~ at a trial point, its grid sums left in `trial`.
  double eta_trial = eta;
  bool bound_trial = true, active_trial = true;
  auto trial_value = [&](const Vec& m, double warm) {
    const RepsEta p = es::solve_reps_eta(R_ + phi_ * m, epsilon_, warm);
    eta_trial = p.eta;
    bound_trial = p.on_bound;
    active_trial = p.active;
    grid_sums(m, trial);
    ++sol.line_search_evaluations;
    return sample_terms(eta_trial, m, false).value + beta_ * (trial.log_partition + log_cell_volume_);
  };
  auto accept_trial = [&](const Vec& m) {
    mu = m;
    eta = eta_trial;
    on_bound = bound_trial;
    active = active_trial;
    std::swap(current, trial);
  };

  Mat H;                  // the profile Hessian at the point it was last taken
  Eigen::LDLT<Mat> ldlt;  // of H with the damping lambda * |diag H| added
  bool stale = true;      // H belongs to an earlier point
  bool fresh = false;     // H was taken at the current point
  double lambda = 1e-8;   // Levenberg-Marquardt damping, relative to the Hessian's diagonal
  auto factor = [&] {
    Mat Hd = H;
    Hd.diagonal() += lambda * H.diagonal().cwiseAbs().cwiseMax(1e-300);
    ldlt.compute(Hd);
  };
  const double polish_tolerance = 1e-3 * tolerance;
  int it = 0, failures = 0;
  for (; it < max_iterations && gnorm >= polish_tolerance; ++it) {
    if (stale && !active) {
      // The bound is inactive here (R + mu.phi has no spread yet: a constant task reward at
      // mu = 0), eta sits at its lower limit and the sample term is max_i (R_i + mu.phi_i),
      // piecewise linear: its Hessian Cov_w(phi) / eta is an artefact of eta's limit and would
      // freeze mu. The grid term's curvature alone gives the step out.
      H = grid_covariance(current, ev.grid_mean) / beta_;
      factor();
      ++sol.hessian_evaluations;
      stale = false;
      fresh = true;
    } else if (stale) {
      // At the point of ev: its grid mean, the same numbers, is not taken again.
      const DualEvaluation hev = combine(eta, mu, current, true, &ev.grid_mean);
      H = hev.hessian.bottomRightCorner(K, K);
      const double h_ee = hev.hessian(0, 0);
      if (h_ee > 0) H -= hev.hessian.block(1, 0, K, 1) * hev.hessian.block(0, 1, 1, K) / h_ee;
      factor();
      ++sol.hessian_evaluations;
      stale = false;
      fresh = true;
    }
    const Vec grad = ev.gradient.tail(K);
    const Vec step = -ldlt.solve(grad);
    const double slope = grad.dot(step);
    if (!step.allFinite() || !(slope < 0)) {
      if (!fresh) {
        stale = true;
      } else {
        lambda = std::max(lambda * 10, 1e-12);
        factor();
      }
      if (++failures > 40) break;
      continue;
    }
    // Near the optimum the decrease Newton promises (-slope / 2) drops below the round-off of
    // g itself and a value comparison decides nothing: there a full step is kept if it shrinks
    // the gradient, and the solve ends when it no longer does.
    if (gnorm < 10 * tolerance || -slope < 1e-15 * std::max(1.0, std::abs(ev.value))) {
      const Vec mu_new = mu + step;
      trial_value(mu_new, eta);
      const DualEvaluation ev_new = combine(eta_trial, mu_new, trial, false);
      const double gnorm_new = ev_new.gradient.tail(K).lpNorm<Eigen::Infinity>();
      if (!(gnorm_new < gnorm)) {
        if (fresh) break;
        stale = true;  // try again with the Hessian of this point
        continue;
      }
      accept_trial(mu_new);
      stale = gnorm_new > 0.1 * gnorm;
      fresh = false;
      ev = ev_new;
      gnorm = gnorm_new;
      continue;
    }
    double t = 1.0, value = 0.0;
    bool accepted = false;
    for (int ls = 0; ls < 30; ++ls, t *= 0.5) {
      value = trial_value(mu + t * step, eta);
      if (std::isfinite(value) && value <= ev.value + 1e-4 * t * slope) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      // A stale Hessian first; then more damping (the quadratic model is poor at this scale).
      if (!fresh) {
        stale = true;
      } else {
        lambda *= 10;
        factor();
      }
      if (++failures > 40) break;
      continue;
    }
    accept_trial(mu + t * step);
    if (t == 1.0) {
      // The model predicted a decrease of -slope / 2 at t = 1; half as much again means the dual
      // is flatter than its model along the step, so try doubling it while that pays.
      double decrease = ev.value - value;
      while (t < 1024 && decrease > 0.75 * t * -slope) {
        const double longer = trial_value(mu + t * step, eta);  // mu is already at t * step
        if (!(std::isfinite(longer) && longer < value)) break;
        accept_trial(mu + t * step);
        decrease += value - longer;
        value = longer;
        t *= 2;
      }
    }
    // Trust-region-like damping: a step that had to be cut hard means the quadratic model is
    // poor at this scale (the dual is exponential in mu), so damp the next one more.
    if (t >= 1.0) {
      lambda = std::max(lambda * 0.1, 1e-12);
    } else if (t < 0.1) {
      lambda = std::max(lambda, 1e-6) * 10;
    }
    ev = combine(eta, mu, current, false);
    const double gnorm_new = ev.gradient.tail(K).lpNorm<Eigen::Infinity>();
    stale = !(t == 1.0 && gnorm_new <= 0.1 * gnorm);
    fresh = false;
    gnorm = gnorm_new;
  }
  sol.eta = eta;
  sol.mu = mu;
  sol.value = ev.value;
  sol.weights = ev.weights;
  sol.grid_density = current.e.reshaped() / current.sum;
  current.e.swap(grid_e_[0]);
  trial.e.swap(grid_e_[1]);
  sol.gradient_norm = ev.gradient.lpNorm<Eigen::Infinity>();
  sol.iterations = it;
  sol.sample_kl = sample_kl(sol.weights);
  sol.converged = sol.gradient_norm < tolerance * 10 && on_bound;
  return sol;
}

}  // namespace es

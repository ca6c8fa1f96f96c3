#pragma once
// The dual of the Empowered Skills policy update, eq. 7 of the paper, on a sample set:
//
//   g(eta, mu) = eta * epsilon
//              + eta * log( 1/N sum_i exp((R_i + mu . phi(o_i)) / eta) )
//              + beta * log( sum_c exp(-mu . phi(o_c) / beta) * cell_volume )
//
// where the first expectation is the sample estimate of the integral over q(theta) and the
// second sum is the midpoint rule over the outcome domain (continuous outcomes, Sec. II-C/D) or
// the plain sum over classes with indicator features (finite outcomes, Sec. II-B; cell volume
// 1). With no features (K = 0) it is exactly episodic REPS' dual g(eta) = eta*eps +
// eta*log mean exp(R/eta). The dual is jointly convex; its derivatives, with
// a_i = (R_i + mu.phi_i)/eta, weights w = softmax(a) and grid density q = softmax(-mu.phi_c/beta):
//   dg/deta      = epsilon + log mean exp(a) - E_w[a]
//   dg/dmu       = E_w[phi] - E_q[phi]
//   d2g/deta2    = Var_w(a) / eta
//   d2g/dmu2     = Cov_w(phi) / eta + Cov_q(phi) / beta
//   d2g/deta dmu = -Cov_w(a, phi) / eta
// All sums are log-sum-exps with the maximum subtracted, and every mean is taken of values
// centred on their maximum: with rewards of 1e4 and eta of 0.1, a_i is 1e5 and its spread 1,
// and log mean exp(a) - E_w[a] computed from the raw a_i would keep only 11 digits.
//
// The grid sums cost C * K per evaluation and C * K^2 / 2 per Hessian (C = 4096 cells on the
// reacher): features factored per axis (outcomes/grid_features.hpp) turn them into products of
// 64 x K matrices (engine/core/matrix_product.hpp: AVX2 where the CPU has it, Eigen's bits
// everywhere); the slow dense form of the same solver is kept in
// empowered_dual_reference.hpp as the reference the tests and the bench compare against.
#include <vector>

#include "engine/core/types.hpp"
#include "engine/outcomes/grid_features.hpp"

namespace es {

struct DualEvaluation {
  double value = 0.0;
  Vec gradient;      // (1 + K): d/deta, then d/dmu
  Mat hessian;       // (1 + K) x (1 + K)
  Vec weights;       // w_i, normalised
  Vec grid_density;  // q_c, normalised (empty when K = 0)
  Vec grid_mean;     // E_q[phi] (empty when K = 0)
};

struct DualSolution {
  double eta = 1.0;
  Vec mu;
  double value = 0.0;
  Vec weights;       // normalised sample weights w_i
  Vec grid_density;  // q_c
  double gradient_norm = 0.0;
  int iterations = 0;
  int line_search_evaluations = 0;
  int hessian_evaluations = 0;
  // The gradient in mu is below 10 * tolerance and eta meets the KL bound (sample_kl <=
  // epsilon, with equality unless the bound is inactive).
  bool converged = false;
  double sample_kl = 0.0;  // KL(w || uniform) = sum w_i log(N w_i): the bound the dual enforces
};

// KL(w || uniform) = sum_i w_i log(N w_i) of normalised sample weights.
double sample_kl(const Vec& w);

// REPS' dual in eta alone for rewards r, g(eta) = eta*eps + eta*log mean exp(r/eta), minimised
// from the warm start eta0 (ignored unless positive and finite) inside a bracket scaled by the
// spread of r itself (1e-8 to 1e8 times max r - min r, floored at round-off of |r|), so that the
// same call serves REPS' rewards and Empowered's R + mu.phi.
struct RepsEta {
  double eta = 1.0;
  // The KL bound is met: sample KL = epsilon to round-off, or below it when the bound is
  // inactive (all r equal, or epsilon >= log N). False only when eta ran into the upper end of
  // the bracket with the KL still above epsilon.
  bool on_bound = true;
  // eta inside the bracket with g'(eta) = 0 (the bound holds with equality); false when it is
  // inactive (eta at the lower end: uniform weights already meet it) or broken.
  bool active = true;
};
RepsEta solve_reps_eta(const Vec& r, double epsilon, double eta0);

// Memory for one dual's grid sums, lent to it for its lifetime and kept by the caller between
// solves (EmpoweredUpdate keeps one per grid level). A reacher solve needs ~0.5 MB of matrices;
// freed at the end of every update, the heap gave them back to the kernel and the next update
// page-faulted them in again: 0.4-0.8 ms of a 1.5 ms update.
class DualWorkspace {
 private:
  friend class EmpoweredDual;
  Mat buffers_[8];
  bool lent_ = false;
};

class EmpoweredDual {
 public:
  // R: N rewards; phi: N x K sample features; grid: the C x K features at the quadrature points.
  // `workspace` (optional, not shared with another live dual) lends the grid sums their memory.
  EmpoweredDual(Vec R, Mat phi, GridFeatures grid, double log_cell_volume, double epsilon, double beta,
                DualWorkspace* workspace = nullptr);
  ~EmpoweredDual();
  EmpoweredDual(const EmpoweredDual&) = delete;
  EmpoweredDual& operator=(const EmpoweredDual&) = delete;
  EmpoweredDual(Vec R, Mat phi, Mat grid_phi, double log_cell_volume, double epsilon, double beta)
      : EmpoweredDual(std::move(R), std::move(phi), GridFeatures::from_dense(std::move(grid_phi)), log_cell_volume,
                      epsilon, beta) {}
  // REPS: no outcome term.
  EmpoweredDual(Vec R, double epsilon);

  int feature_count() const { return static_cast<int>(phi_.cols()); }
  DualEvaluation evaluate(double eta, const Vec& mu, bool with_hessian = true) const;
  // g(eta, mu) alone, bit for bit evaluate(eta, mu).value: what a line search needs.
  double value(double eta, const Vec& mu) const;
  // Damped Newton on the analytic Hessian with backtracking, from (eta0, mu0).
  DualSolution solve(double eta0, const Vec& mu0, double tolerance = 1e-9, int max_iterations = 500) const;
  // Solves REPS' 1-D dual for eta (mu = 0, the outcome term ignored); a good warm start.
  double solve_reps_eta(double eta0) const;

 private:
  // The grid sums at one mu: exp(b_c - max b) with b = -grid_phi mu / beta (n_x x n_y when
  // factored, C x 1 otherwise), their sum and log sum_c exp(b_c). The solver keeps two, the
  // current point's and a trial point's, and swaps them when a step is accepted.
  //
  // Cells more than 50 below the maximum exponent are set to exactly zero: all 4096 of them
  // together weigh less than 1e-18 of the largest, below the round-off of any sum they enter,
  // and a concentrated density (the first updates of a run) then costs neither their
  // exponentials nor their rows in the moment products. [i0, i0 + ni) x [j0, j0 + nj) bounds
  // the `nonzero` cells left (j0 = 0, nj = 1 for a dense grid); when they fill less than a
  // quarter of that box (a density on separate clusters), the moments gather them instead.
  struct GridSums {
    Mat e;
    double sum = 0.0;
    double log_partition = 0.0;
    Eigen::Index i0 = 0, ni = 0, j0 = 0, nj = 0, nonzero = 0;
  };
  // The nonzero cells' features (rows) and exp(b_c - max b) of a sparse GridSums.
  void gather(const GridSums& g, Eigen::Ref<Mat> phi, Vec& e) const;
  bool sparse(const GridSums& g) const { return 4 * g.nonzero < g.ni * g.nj; }
  void grid_sums(const Vec& mu, GridSums& out) const;
  Vec grid_mean(const GridSums& g) const;                         // E_q[phi]
  Mat grid_covariance(const GridSums& g, const Vec& mean) const;  // Cov_q(phi)
  // The sample part of g at (eta, mu): weights, value, d/deta and, if asked, the Hessian's
  // sample terms.
  DualEvaluation sample_terms(double eta, const Vec& mu, bool with_hessian) const;
  // evaluate() from grid sums already taken at mu.
  // `known_mean`: grid_mean(g), already taken.
  DualEvaluation combine(double eta, const Vec& mu, const GridSums& g, bool with_hessian,
                         const Vec* known_mean = nullptr) const;

  Vec R_;
  Mat phi_;
  GridFeatures grid_;
  double log_cell_volume_ = 0.0, epsilon_ = 1.0, beta_ = 0.0;
  // Factored grids: X_k X_l and Y_k Y_l for the K(K+1)/2 pairs k <= l, for Cov_q as one product.
  Mat pair_x_, pair_y_;
  // Matrix-product workspaces of the grid sums, allocated once at their largest (products write
  // into their top rows); a dual is used by one thread.
  mutable Mat work_a_, work_b_, work_t_, work_g_;
  mutable Mat grid_e_[2];                                    // the exponentials of solve()'s current and trial points
  mutable std::vector<double> nonzero_rows_, nonzero_cols_;  // grid_sums()' flags per row and column
  DualWorkspace* workspace_ = nullptr;
  Mat* buffer(int i);
};

}  // namespace es

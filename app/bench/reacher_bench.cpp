// Reacher timings against two physics floors: 50 bare Box2D rollouts of the same length (the
// same kinematic links stepped 100 times in a fresh world, no DMP, no reward, no outcomes: what
// a rollout cost before it stopped stepping a world, the floor issue 12's aims were set against),
// and the Box2D work of each algorithm's own rollouts (own_rollouts_physics: now the contact
// tests and the one step that gives the final points).
// One-thread figures are CPU time, so that they hold on a machine others are loading; the
// figures on several threads are wall time.
#include <box2d/box2d.h>

#include <cstdio>
#include <map>
#include <ostream>
#include <stdexcept>
#include <vector>

#include "app/bench/bench.hpp"
#include "engine/algorithms/algorithm_registry.hpp"
#include "engine/algorithms/empowered_dual_reference.hpp"
#include "engine/algorithms/empowered_update.hpp"
#include "engine/core/matrix_product.hpp"
#include "engine/core/thread_pool.hpp"
#include "engine/learning/experiment.hpp"
#include "engine/learning/learner.hpp"
#include "engine/tasks/reacher/link_sweep.hpp"
#include "engine/tasks/reacher/reacher_task.hpp"

namespace es::app::bench {
namespace {

// beta in the paper's units (Table I's beta = 1000, 1 in reward units at the reacher's beta_unit:
// the setting of the recorded dumps in tests/engine/data), and the paper's largest.
constexpr double kBeta = 1000.0;
constexpr double kLargeBeta = 10000.0;
constexpr double kEpsilon = 0.5;
constexpr int kRunIterations = 75;

void bare_box2d_rollout(int links, int steps) {
  b2World world(b2Vec2(0, 0));
  std::vector<b2Body*> bodies;
  for (int j = 0; j < links; ++j) {
    b2BodyDef def;
    def.type = b2_kinematicBody;
    def.position.Set(0.0f, 0.5f + static_cast<float>(j));
    b2Body* b = world.CreateBody(&def);
    b2PolygonShape box;
    box.SetAsBox(0.5f, 0.03f);
    b2FixtureDef fd;
    fd.shape = &box;
    fd.isSensor = true;
    b->CreateFixture(&fd);
    bodies.push_back(b);
  }
  for (int k = 0; k < steps; ++k) {
    for (auto* b : bodies) {
      b->SetTransform(b->GetPosition(), b->GetAngle());
      b->SetLinearVelocity(b2Vec2(0.1f, 0.0f));
      b->SetAngularVelocity(0.1f);
    }
    world.Step(0.01f, 1, 1);
  }
}

UpdateSettings settings(double beta) {
  UpdateSettings s;
  s.epsilon = kEpsilon;
  s.beta = beta;
  s.beta_unit = ReacherOptions{}.beta_unit;  // the default task's, as the Learner sets it
  return s;
}

// `empowered run --task reacher --iterations 75 --samples 50 --trials 1 --threads 1`.
ExperimentConfig run_config(const std::string& algo) {
  ExperimentConfig config;
  config.task = "reacher";
  config.algorithm = algo;
  config.iterations = kRunIterations;
  config.samples = 50;
  config.trials = 1;
  config.seed = 1;
  config.threads = 1;
  config.update = settings(kBeta);
  return config;
}

// The Box2D work of a run's own rollouts: iteration by iteration, the link poses of its 50
// samples computed from their joint trajectories (not timed, and few enough to stay in cache as
// a rollout's own do), then given to sweep_links, the rollout's own Box2D code. This is the
// issue's "bare physics for the same rollouts". Without obstacles it is one Box2D step a rollout
// (the final points), so the iteration's ratio to it says how little physics is left, not how
// slow the learner is.
double own_rollouts_physics(const ReacherTask& task, const std::string& algo) {
  ExperimentHooks keep_all;
  keep_all.keep_last = kRunIterations;
  const ExperimentResult run = run_experiment(run_config(algo), keep_all);
  const std::vector<RecordedIteration>& recorded = run.trials.at(0).recorded;
  if (recorded.size() != static_cast<std::size_t>(kRunIterations)) {
    throw std::logic_error("bench: the run kept " + std::to_string(recorded.size()) + " iterations, not " +
                           std::to_string(kRunIterations));
  }
  const ReacherOptions& ro = task.reacher_options();
  double total = 0.0;
  std::vector<LinkPoses> poses;
  for (const RecordedIteration& r : recorded) {
    poses.clear();
    for (Eigen::Index i = 0; i < r.theta.rows(); ++i) {
      poses.push_back(link_poses(task.joint_trajectory(r.theta.row(i).transpose()).position, ro.link_length));
    }
    total += cpu_seconds_per_call(
        [&] {
          for (const LinkPoses& p : poses) sweep_links(p, ro.link_length, ro.dt, ro.obstacles, nullptr);
        },
        0.0, 3);
  }
  return total;
}

}  // namespace

void reacher_section(std::ostream& out, const BenchOptions& o, BenchFigures& f) {
  out << "reacher (5 links, 100 steps of 10 ms, 50 samples per iteration, beta " << kBeta << " (paper units), epsilon "
      << kEpsilon << "; 1-thread figures in CPU time, the others wall time)\n";
  auto task = std::make_shared<ReacherTask>(ReacherOptions{});
  const Gaussian pi = task->initial_policy();
  Rng rng(1);
  const Mat theta = pi.sample(rng, 50);
  std::size_t next = 0;
  const double rollout = cpu_seconds_per_call(
      [&] { task->rollout(theta.row(static_cast<Eigen::Index>(next++ % 50)).transpose(), 0, false); }, o.min_seconds);
  const double bare = cpu_seconds_per_call([&] { bare_box2d_rollout(5, 100); }, o.min_seconds);
  const double bare50 = cpu_seconds_per_call(
      [&] {
        for (int i = 0; i < 50; ++i) bare_box2d_rollout(5, 100);
      },
      o.min_seconds);
  // The same samples with the trace a live session keeps for its replay, and among obstacles
  // (two circles and a box where the initial samples sweep), whose contacts Box2D tests each step.
  const double traced = cpu_seconds_per_call(
      [&] { task->rollout(theta.row(static_cast<Eigen::Index>(next++ % 50)).transpose(), 0, true); }, o.min_seconds);
  ReacherOptions among_obstacles;
  among_obstacles.obstacles.resize(3);
  among_obstacles.obstacles[0].center = Eigen::Vector2d(2.5, 0.8);
  among_obstacles.obstacles[1].center = Eigen::Vector2d(3.5, -0.8);
  among_obstacles.obstacles[1].shape = ReacherObstacle::Shape::kBox;
  among_obstacles.obstacles[2].center = Eigen::Vector2d(1.0, 1.5);
  const ReacherTask obstacle_task(among_obstacles);
  const double obstacles = cpu_seconds_per_call(
      [&] { obstacle_task.rollout(theta.row(static_cast<Eigen::Index>(next++ % 50)).transpose(), 0, false); },
      o.min_seconds);
  line(out, "rollout (DMP + Box2D + reward + outcomes)", rollout, ratio_text("ratio to bare", rollout / bare));
  line(out, "rollout with its trace (a live session's)", traced);
  line(out, "rollout among 3 obstacles", obstacles);
  line(out, "bare Box2D rollout (the physics floor)", bare);
  line(out, "50 bare Box2D rollouts, 1 thread", bare50);
  f.add("reacher.rollout_ms", rollout * 1e3);
  f.add("reacher.traced_rollout_ms", traced * 1e3);
  f.add("reacher.obstacles3_rollout_ms", obstacles * 1e3);
  f.add("reacher.bare_rollout_ms", bare * 1e3);
  f.add("reacher.rollout_ratio", rollout / bare);
  f.add("reacher.bare_rollouts_50_ms", bare50 * 1e3);

  // One update of each algorithm on a realistic sample set (the 10th iteration of a run), with
  // the update object kept from call to call as a run keeps it.
  for (const AlgorithmEntry& a : algorithm_registry()) {
    const std::string& algo = a.name;
    for (const double beta : {kBeta, kLargeBeta}) {
      if (!a.uses_beta && beta != kBeta) continue;
      Learner learner(task, algo, "middle-joint", 50, 1, 0);
      const UpdateSettings s = settings(beta);
      for (int i = 0; i < 9; ++i) learner.step(s, nullptr, false);
      const IterationResult it = learner.step(s, nullptr, false);
      const double update = update_seconds(algo, learner, it, s, o.min_seconds);
      const std::string name = algo + (beta == kBeta ? "" : "_beta10000");
      line(out, "update " + name, update);
      f.add("reacher.update_ms." + name, update * 1e3);
      if (algo != "empowered" || beta != kBeta) continue;

      // The same dual on the same features, solved by the kept dense reference (the solver
      // before this one) and by the update's path.
      const OutcomeSpace& space = learner.outcome_space();
      const OutcomeGrid grid =
          EmpoweredUpdate::integration_grid(EmpoweredUpdate::clamp_to_domain(it.outcomes, space), space, s);
      Mat outcomes = it.outcomes;
      const Vec half = (grid.hi - grid.lo) / (2.0 * grid.cells_per_axis);
      for (Eigen::Index a = 0; a < outcomes.cols(); ++a) {
        outcomes.col(a) = outcomes.col(a).cwiseMax(grid.lo[a] + half[a]).cwiseMin(grid.hi[a] - half[a]);
      }
      Rng r(2);
      const RbfFeatures features = RbfFeatures::choose(outcomes, s.features, r, RbfFeatures::min_bandwidth(grid));
      const Mat phi = features.evaluate(outcomes);
      const double eta0 = solve_reps_eta(it.rewards, s.epsilon, -1).eta;
      DualWorkspace fine, coarse;
      DualSolution fast, slow;
      const double fast_time = cpu_seconds_per_call(
          [&] {
            fast = solve_on_grid(it.rewards, phi, features, grid, s.epsilon, s.reward_beta(), eta0, &fine, &coarse);
          },
          o.min_seconds);
      // The same solver with every matrix product Eigen's (what it runs on a CPU without AVX2):
      // the same numbers, so only the time is compared.
      allow_avx2_products(false);
      DualSolution eigen_products;
      const double eigen_time = cpu_seconds_per_call(
          [&] {
            eigen_products =
                solve_on_grid(it.rewards, phi, features, grid, s.epsilon, s.reward_beta(), eta0, &fine, &coarse);
          },
          o.min_seconds);
      allow_avx2_products(true);
      const bool same_bits = eigen_products.value == fast.value && eigen_products.weights == fast.weights;
      const double slow_time = cpu_seconds_per_call(
          [&] {
            const ReferenceEmpoweredDual reference(it.rewards, phi, features.evaluate(grid.points),
                                                   grid.log_cell_volume, s.epsilon, s.reward_beta());
            slow = reference.solve(reference.solve_reps_eta(-1), Vec::Zero(phi.cols()));
          },
          o.min_seconds);
      const double dw = (fast.weights - slow.weights).cwiseAbs().maxCoeff();
      char extra[160];
      std::snprintf(extra, sizeof extra, "%.1fx faster; weights within %.1e, dual value within %.1e relative",
                    slow_time / fast_time, dw, std::abs(fast.value - slow.value) / std::abs(slow.value));
      line(out, "eq. 7 dual, dense reference solver", slow_time);
      line(out, "eq. 7 dual, the update's solver", fast_time, extra);
      char products[160];
      std::snprintf(products, sizeof products, "the solver's products %s: %.2fx as long%s", product_kernel_name(),
                    eigen_time / fast_time, same_bits ? ", the same bits" : ", DIFFERENT NUMBERS");
      line(out, "eq. 7 dual, every product Eigen's", eigen_time, products);
      f.add("reacher.dual_ms.eigen_products", eigen_time * 1e3);
      f.add("reacher.dual_products_speedup", eigen_time / fast_time);
      f.add("reacher.dual_ms.reference", slow_time * 1e3);
      f.add("reacher.dual_ms.empowered", fast_time * 1e3);
      f.add("reacher.dual_speedup", slow_time / fast_time);
      f.add("reacher.dual_weights_max_difference", dw);
    }
  }

  // Per algorithm, the Box2D work of its run's own rollouts: the first 75 iterations, of which
  // the iteration timings below step through the first 40 to 80 (--min-seconds 0.5 to 1).
  std::map<std::string, double> own_physics;
  for (const std::string algo : {"reps", "empowered"}) {
    const double own = own_physics[algo] = own_rollouts_physics(*task, algo);
    line(out, "Box2D work of the " + algo + " run's own 75 x 50 rollouts", own,
         ratio_text("to the bare floor's:", own / (kRunIterations * bare50)));
    f.add("reacher.run_ms.own_rollouts_physics." + algo, own * 1e3);
  }

  std::vector<int> thread_counts{1};
  if (o.threads > 1) thread_counts.push_back(o.threads);
  for (int threads : thread_counts) {
    double iteration_reps = 0;
    for (const std::string algo : {"reps", "empowered"}) {
      ThreadPool pool(static_cast<std::size_t>(threads));
      Learner learner(task, algo, "middle-joint", 50, 1, 0);
      const UpdateSettings s = settings(kBeta);
      auto step = [&] { learner.step(s, &pool, false); };
      const double iteration =
          threads == 1 ? cpu_seconds_per_call(step, o.min_seconds) : seconds_per_call(step, o.min_seconds);
      if (algo == "reps") iteration_reps = iteration;
      std::string extra = ratio_text("ratio to 50 bare Box2D rollouts (1 thread):", iteration / bare50);
      if (algo == "empowered") extra += ratio_text(", to REPS:", iteration / iteration_reps);
      const double own = own_physics.at(algo) / kRunIterations;  // per iteration
      if (threads == 1) extra += ratio_text(", to its own rollouts' Box2D work:", iteration / own);
      line(out, "iteration " + algo + " on " + std::to_string(threads) + " thread(s)", iteration, extra);
      f.add("reacher.iteration_ms." + algo + "_" + threads_name(threads), iteration * 1e3);
      f.add("reacher.iteration_ratio." + algo + "_" + threads_name(threads), iteration / bare50);
      if (algo == "empowered") {
        f.add("reacher.iteration_ratio.empowered_to_reps_" + threads_name(threads), iteration / iteration_reps);
      }
      if (threads == 1) f.add("reacher.iteration_ratio_own_physics." + algo + "_1thread", iteration / own);
    }
  }

  // Whole runs as `empowered run` does them (run_config; every iteration's metrics included),
  // against the synthetic floor's 75 x 50 rollouts and against the Box2D work of their own.
  const double bare_run = kRunIterations * bare50;
  line(out, "bare physics of a run's 75 x 50 rollouts", bare_run);
  f.add("reacher.run_ms.bare_physics", bare_run * 1e3);
  for (const std::string algo : {"reps", "empowered"}) {
    const ExperimentConfig config = run_config(algo);
    const double run = cpu_seconds_per_call([&] { run_experiment(config, ExperimentHooks{}); }, 0.0, 2);
    line(out, "run of 75 iterations, " + algo + ", 1 thread", run,
         ratio_text("ratio to its bare physics", run / bare_run) +
             ratio_text(", to its own rollouts' Box2D work:", run / own_physics.at(algo)));
    f.add("reacher.run_ms." + algo, run * 1e3);
    f.add("reacher.run_ratio." + algo, run / bare_run);
    f.add("reacher.run_ratio_own_physics." + algo, run / own_physics.at(algo));
  }
}

}  // namespace es::app::bench

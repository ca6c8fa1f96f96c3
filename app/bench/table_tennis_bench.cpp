// `empowered bench`, table tennis section: one rollout against its physics floor (the bare
// Bullet world stepped as long), one update of each algorithm, and learning iterations of 50
// samples, Empowered Skills against REPS in the same run. One-thread figures are CPU time, the
// others wall time.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "app/bench/bench.hpp"
#include "engine/core/thread_pool.hpp"
#include "engine/learning/learner.hpp"
#include "engine/tasks/table_tennis/launcher.hpp"
#include "engine/tasks/table_tennis/table_tennis_task.hpp"
#include "engine/tasks/table_tennis/table_tennis_world.hpp"

namespace es::app::bench {
namespace {

// beta in the paper's units: Table II's beta = 100 (1 in reward units at the task's beta_unit,
// the setting of the recorded table tennis dump of tests/engine/data).
constexpr double kBeta = 100.0;
constexpr double kEpsilon = 0.3;

}  // namespace

void table_tennis_section(std::ostream& out, const BenchOptions& o, BenchFigures& f) {
  auto task = std::make_shared<TableTennisTask>(TableTennisOptions{});
  const TableTennisOptions& opt = task->table_tennis_options();
  Rng rng(1);
  const Mat thetas = task->initial_policy().sample(rng, 50);

  // Steps of each sampled rollout, so that the floor steps the same episodes.
  std::vector<int> steps;
  double rollout = 0.0;
  {
    std::size_t i = 0;
    rollout = cpu_seconds_per_call(
        [&] {
          task->rollout(thetas.row(static_cast<Eigen::Index>(i % 50)).transpose(), i, false);
          ++i;
        },
        o.min_seconds, 50);
  }
  for (Eigen::Index i = 0; i < thetas.rows(); ++i) {
    const Rollout r = task->rollout(thetas.row(i).transpose(), 0, true);
    steps.push_back(static_cast<int>(std::lround(std::any_cast<const TableTennisTrace&>(r.trace).ball_path.size() *
                                                 std::any_cast<const TableTennisTrace&>(r.trace).dt / opt.dt)));
  }
  std::sort(steps.begin(), steps.end());
  const int median_steps = steps[steps.size() / 2];

  const Eigen::Isometry3d rest = task->arm().forward_kinematics(task->plan().q_rest).racket;
  auto bare_world = [&](int n_steps) {
    return cpu_seconds_per_call(
        [&] {
          TableTennisWorld world(opt);
          world.set_ball(nominal_serve(opt));
          world.place_racket(rest);
          for (int n = 0; n < n_steps; ++n) {
            world.move_racket(rest);
            world.step();
          }
        },
        o.min_seconds);
  };
  const double floor = bare_world(median_steps);
  // A rollout shares the ball's flight up to the stroke's start, so it steps fewer times.
  const int simulated_steps = median_steps - task->stroke_start_step();
  const double floor_simulated = bare_world(simulated_steps);

  char head[200];
  std::snprintf(head, sizeof head,
                "table tennis (Bullet, %.3g ms steps, median episode %d steps, beta %g (paper units), epsilon %g; "
                "1-thread figures in CPU time, the others wall time)\n",
                opt.dt * 1e3, median_steps, kBeta, kEpsilon);
  out << head;
  line(out, "rollout", rollout);
  line(out, "bare Bullet world, same steps", floor, ratio_text("rollout / it (aim <= 1.5):", rollout / floor));
  line(out, "bare Bullet world, " + std::to_string(simulated_steps) + " steps", floor_simulated,
       ratio_text("rollout / it (the steps a rollout simulates):", rollout / floor_simulated));
  f.add("table_tennis.rollout_ms", rollout * 1e3);
  f.add("table_tennis.bare_world_ms", floor * 1e3);
  f.add("table_tennis.rollout_ratio", rollout / floor);
  f.add("table_tennis.bare_world_simulated_ms", floor_simulated * 1e3);
  f.add("table_tennis.rollout_ratio_simulated", rollout / floor_simulated);

  UpdateSettings settings;
  settings.epsilon = kEpsilon;
  settings.beta = kBeta;
  settings.beta_unit = task->beta_unit();  // as the Learner sets it
  for (const std::string algo : {"reps", "empowered"}) {
    Learner learner(task, algo, "landing-position", 50, 1, 0);
    for (int i = 0; i < 9; ++i) learner.step(settings, nullptr, false);
    const IterationResult it = learner.step(settings, nullptr, false);
    const double update = update_seconds(algo, learner, it, settings, o.min_seconds);
    line(out, "update " + algo + " (10th iteration's samples)", update);
    f.add("table_tennis.update_ms." + algo, update * 1e3);
  }

  std::vector<int> thread_counts{1};
  if (o.threads > 1) thread_counts.push_back(o.threads);
  for (int threads : thread_counts) {
    ThreadPool pool(static_cast<std::size_t>(threads));
    double iteration_reps = 0;
    for (const std::string algo : {"reps", "empowered"}) {
      Learner learner(task, algo, "landing-position", 50, 1, 0);
      auto step = [&] { learner.step(settings, &pool, false); };
      const double iteration =
          threads == 1 ? cpu_seconds_per_call(step, o.min_seconds) : seconds_per_call(step, o.min_seconds);
      std::string extra;
      if (algo == "reps") {
        iteration_reps = iteration;
        extra = "(aim <= 100 on 2 threads)";
      } else {
        extra = ratio_text("ratio to REPS (aim <= 1.1):", iteration / iteration_reps);
        f.add("table_tennis.iteration_ratio.empowered_to_reps_" + threads_name(threads), iteration / iteration_reps);
      }
      line(out, "iteration " + algo + ", 50 samples, " + std::to_string(threads) + " thread(s)", iteration, extra);
      f.add("table_tennis.iteration_ms." + algo + "_" + threads_name(threads), iteration * 1e3);
    }
  }
}

}  // namespace es::app::bench

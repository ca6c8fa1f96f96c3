// `empowered select`: the skill of a library expected to reach a target outcome, run and
// measured (engine/library/skill_selection.hpp). One target (--target X[,Y]), or a batch drawn
// inside the library's reach or over the task's region of interest (--targets hull|region
// --count N) with the median and 90th percentile distance between requested and achieved outcome.
#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <sstream>
#include <thread>

#include "app/commands/commands.hpp"
#include "app/commands/flag_values.hpp"
#include "app/commands/progress_bar.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/json_options.hpp"
#include "engine/core/limits.hpp"
#include "engine/core/thread_pool.hpp"
#include "engine/library/skill_selection.hpp"

namespace es::app {
namespace {

constexpr double kMaxTargetCoordinate = 1e6;

Vec parse_target(const std::string& text, int dim) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ','))
    v.push_back(number_flag("--target", part, -kMaxTargetCoordinate, kMaxTargetCoordinate));
  if (text.empty() || text.back() == ',') throw InputError("--target '" + text + "' has an empty coordinate");
  if (static_cast<int>(v.size()) != dim) {
    throw InputError("--target '" + text + "' has " + std::to_string(v.size()) +
                     " coordinate(s); the library's outcome space has " + std::to_string(dim));
  }
  return Eigen::Map<const Vec>(v.data(), static_cast<Eigen::Index>(v.size()));
}

nlohmann::json result_json(const SelectionResult& r) {
  nlohmann::json j = {{"requested", to_json(r.requested)},
                      {"target", to_json(r.target)},
                      {"inside_reach", r.inside},
                      {"theta", to_json(r.theta)},
                      {"achieved", to_json(r.achieved)},
                      {"reward", r.reward},
                      {"distance", r.distance},
                      {"estimate_achieved", to_json(r.estimate_achieved)},
                      {"estimate_distance", r.estimate_distance},
                      {"rollouts", r.rollouts},
                      {"valid", r.valid}};
  if (!r.message.empty()) j["message"] = r.message;
  return j;
}

nlohmann::json distance_stats(const std::vector<double>& d) {
  return {{"median", quantile(d, 0.5)}, {"p90", quantile(d, 0.9)}, {"mean", [&] {
                                                                      double s = 0;
                                                                      for (double x : d) s += x;
                                                                      return s / static_cast<double>(d.size());
                                                                    }()}};
}

}  // namespace

void add_select_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("select", "Pick the skill of a library that reaches a target outcome, and run it");
  struct Options {
    std::string library, target, targets, count = "100", refine = "0", seed = "1", neighbours = "20", threads = "0",
                                          out;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--library", o->library, "skill library (empowered library build)")->required();
  cmd->add_option("--target", o->target, "target outcome X[,Y] in the library's outcome space");
  cmd->add_option("--targets", o->targets,
                  "a batch of targets: 'hull' (inside the library's reach) or 'region' "
                  "(the task's region of interest)");
  cmd->add_option("--count", o->count, "targets of a batch")->capture_default_str();
  cmd->add_option("--refine", o->refine, "rollouts of a local REPS search from the estimate (0: none, else >= 4)")
      ->capture_default_str();
  cmd->add_option("--neighbours", o->neighbours, "skills that carry the local regression (its bandwidth)")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the rollouts and of drawn targets")->capture_default_str();
  cmd->add_option("--threads", o->threads, "threads for a batch (0: all cores); results do not depend on it")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "write the result(s) to this JSON file");
  cmd->callback([o] {
    if (o->target.empty() == o->targets.empty())
      throw InputError("give either --target X[,Y] or --targets hull|region");
    SelectionSettings s;
    s.refine = static_cast<int>(integer_flag("--refine", o->refine, 0, limits::kMaxRefineRollouts));
    if (s.refine != 0 && s.refine < kMinSamplesForRefine) {
      throw InputError("--refine must be 0 or at least " + std::to_string(kMinSamplesForRefine) + " (got " + o->refine +
                       ")");
    }
    s.neighbours = static_cast<int>(integer_flag("--neighbours", o->neighbours, 1, limits::kMaxLibrarySkills));
    s.seed = unsigned64_flag("--seed", o->seed);
    const int threads = static_cast<int>(integer_flag("--threads", o->threads, 0, limits::kMaxThreads));
    if (!o->out.empty()) check_writable_file(o->out, "--out");
    const SkillLibrary library = read_library(o->library);
    const std::shared_ptr<const Task> task = library.make_task();
    const OutcomeSpace& space =
        task->outcome_spaces()[static_cast<std::size_t>(task->outcome_index(library.outcome_space))];
    const OutcomeReach reach(library.outcome);

    if (!o->target.empty()) {
      const SelectionResult r = select_skill(task, library, reach, parse_target(o->target, space.dim), s);
      if (!r.message.empty()) std::cerr << "note: " << r.message << "\n";
      std::cout << "requested " << o->target << "\nachieved ";
      for (Eigen::Index i = 0; i < r.achieved.size(); ++i) std::cout << (i ? "," : "") << r.achieved[i];
      std::cout << "\ndistance " << r.distance << " " << space.unit << " (estimate alone " << r.estimate_distance
                << ")\nreward " << r.reward << "\nrollouts " << r.rollouts << "\n";
      if (!o->out.empty()) write_file_atomically(o->out, result_json(r).dump(1) + "\n");
      return;
    }
    const int count = static_cast<int>(integer_flag("--count", o->count, 1, limits::kMaxSelectTargets));
    // Rollouts of the batch, capped so that a typo cannot ask for days of simulation.
    const long long rollouts = static_cast<long long>(count) * (1 + s.refine);
    if (rollouts > limits::kMaxSelectRollouts) {
      throw InputError("--count " + std::to_string(count) + " x (1 + --refine " + std::to_string(s.refine) + ") = " +
                       std::to_string(rollouts) + " rollouts; at most " + std::to_string(limits::kMaxSelectRollouts));
    }
    const std::vector<Vec> targets = draw_targets(o->targets, reach, space, count, s.seed);
    ProgressBar bar("select", count, isatty(STDERR_FILENO));
    std::vector<SelectionResult> results(targets.size());
    ThreadPool pool(threads > 0 ? static_cast<std::size_t>(threads)
                                : std::max<std::size_t>(1, std::thread::hardware_concurrency()));
    pool.parallel_for(targets.size(), [&](std::size_t i) {
      SelectionSettings si = s;
      si.seed = mix_seed(s.seed, i + 1);
      results[i] = select_skill(task, library, reach, targets[i], si);
      bar.tick();
    });
    bar.finish();
    std::vector<double> d, d0;
    int outside = 0;
    nlohmann::json list = nlohmann::json::array();
    for (const auto& r : results) {
      d.push_back(r.distance);
      d0.push_back(r.estimate_distance);
      outside += !r.inside;
      list.push_back(result_json(r));
    }
    const nlohmann::json summary = {{"library", o->library},
                                    {"algorithm", library.algorithm},
                                    {"beta", library.beta},
                                    {"outcome_space", library.outcome_space},
                                    {"unit", space.unit},
                                    {"targets", o->targets},
                                    {"count", count},
                                    {"refine", s.refine},
                                    {"seed", s.seed},
                                    {"outside_reach", outside},
                                    {"distance", distance_stats(d)},
                                    {"estimate_distance", distance_stats(d0)}};
    std::cout << count << " targets (" << o->targets << ", " << outside << " outside the reach), refine " << s.refine
              << ": distance median " << summary["distance"]["median"].get<double>() << " p90 "
              << summary["distance"]["p90"].get<double>() << " " << space.unit << "\n";
    if (!o->out.empty()) {
      nlohmann::json j = summary;
      j["results"] = list;
      write_file_atomically(o->out, j.dump(1) + "\n");
    }
  });
}

}  // namespace es::app

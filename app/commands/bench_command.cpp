// `empowered bench`: measured timings with their baselines from the same run.
#include <iostream>

#include "app/bench/bench.hpp"
#include "app/commands/commands.hpp"

namespace es::app {

void add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "Time rollouts, updates and iterations against the physics floor");
  auto options = std::make_shared<bench::BenchOptions>();
  auto only = std::make_shared<std::string>();
  cmd->add_option("--threads", options->threads, "threads for the parallel iteration timing");
  cmd->add_option("--min-seconds", options->min_seconds, "minimum time per measurement");
  cmd->add_option("--only", *only, "reacher | table-tennis | render");
  cmd->callback([options, only] {
    if (only->empty() || *only == "reacher") bench::reacher_section(std::cout, *options);
    if (only->empty() || *only == "table-tennis") bench::table_tennis_section(std::cout, *options);
    if (only->empty() || *only == "render") bench::render_section(std::cout, *options);
  });
}

}  // namespace es::app

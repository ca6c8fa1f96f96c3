// `empowered bench`: measured timings with their baselines from the same run; `--json FILE`
// writes every printed figure under a stable name.
#include <iostream>

#include "app/bench/bench.hpp"
#include "app/commands/commands.hpp"
#include "app/commands/flag_values.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/limits.hpp"
#include "engine/core/matrix_product.hpp"

namespace es::app {

namespace {
// The benchmark's sections, as `--only NAME` selects them (one per task, and the renderer's).
struct BenchSection {
  std::string name;
  void (*run)(std::ostream& out, const bench::BenchOptions& options, bench::BenchFigures& figures);
};
const std::vector<BenchSection>& bench_sections() {
  static const std::vector<BenchSection> sections{{"reacher", bench::reacher_section},
                                                  {"table-tennis", bench::table_tennis_section},
                                                  {"render", bench::render_section}};
  return sections;
}
}  // namespace

void add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "Time rollouts, updates and iterations against the physics floor");
  auto options = std::make_shared<bench::BenchOptions>();
  auto only = std::make_shared<std::string>();
  auto threads = std::make_shared<std::string>("2");
  auto min_seconds = std::make_shared<std::string>("0.5");
  auto json = std::make_shared<std::string>();
  cmd->add_option("--threads", *threads,
                  "threads for the parallel iteration timing (1.." + std::to_string(limits::kMaxThreads) + ")");
  cmd->add_option("--min-seconds", *min_seconds, "minimum time per measurement (0.001..600)");
  // An unknown section is an error, not a run that measures nothing.
  std::vector<std::string> names;
  for (const auto& s : bench_sections()) names.push_back(s.name);
  cmd->add_option("--only", *only, "one section: " + CLI::detail::join(names, " | "))->check(CLI::IsMember(names));
  cmd->add_option("--json", *json, "also write every figure to this JSON file (name -> value)");
  cmd->callback([options, only, threads, min_seconds, json] {
    options->threads = static_cast<int>(integer_flag("--threads", *threads, 1, limits::kMaxThreads));
    options->min_seconds = number_flag("--min-seconds", *min_seconds, 0.001, 600);
    if (!json->empty()) check_writable_file(*json, "--json");  // before minutes of measuring
    bench::BenchFigures figures;
    std::cout << "build: ES_SIMD=" << bench::vector_instructions()
              << "; the dual's matrix products: " << product_kernel_name() << "\n";
    for (const auto& s : bench_sections()) {
      if (only->empty() || s.name == *only) s.run(std::cout, *options, figures);
    }
    if (!json->empty()) {
      nlohmann::ordered_json j;
      j["threads"] = options->threads;
      j["min_seconds"] = options->min_seconds;
      j["vector_instructions"] = bench::vector_instructions();
      j["dual_products"] = product_kernel_name();  // "avx2" (chosen at run time) or "eigen"
      j["clock"] = "1thread figures and updates: process CPU time; the others: wall time";
      j["figures"] = figures.to_json();
      write_file_atomically(*json, j.dump(2) + "\n");
      std::cout << "wrote " << *json << "\n";
    }
  });
}

}  // namespace es::app

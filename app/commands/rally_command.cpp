// `empowered rally`: rallies between skills picked from a table tennis library and a predicting
// opponent (engine/rally/rally.hpp). Writes DIR/rallies.csv (one line per rally) and
// DIR/summary.json (the fractions), as a whole.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <set>
#include <thread>

#include "app/commands/commands.hpp"
#include "app/commands/flag_values.hpp"
#include "app/commands/progress_bar.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/limits.hpp"
#include "engine/learning/experiment_config.hpp"
#include "engine/rally/rally.hpp"

namespace es::app {

void add_rally_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("rally", "Play rallies with a table tennis skill library against a predicting opponent");
  struct Options {
    std::string library, opponent = "gaussian", chooser = "adaptive", rallies = "1000", seed = "1", threads = "0",
                         preset, out;
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--library", o->library, "table tennis skill library (empowered library build)")->required();
  cmd->add_option("--opponent", o->opponent, "the opponent's predictor: gaussian | nn")->capture_default_str();
  cmd->add_option("--chooser", o->chooser, "the robot's higher-level policy: fixed | random | adaptive")
      ->capture_default_str();
  cmd->add_option("--rallies", o->rallies, "rallies to play")->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the rallies")->capture_default_str();
  cmd->add_option("--threads", o->threads, "threads for screening the library (0: all cores)")->capture_default_str();
  cmd->add_option("--opponent-preset", o->preset,
                  "rally preset: the opponent's and the adaptive chooser's parameters (assets/presets/opponent.json); "
                  "--opponent sets the model");
  cmd->add_option("--out", o->out, "rally directory to write (rallies.csv, summary.json)")->required();
  cmd->callback([o] {
    RallySettings s;
    s.rallies = static_cast<int>(integer_flag("--rallies", o->rallies, 1, limits::kMaxRallies));
    s.seed = unsigned64_flag("--seed", o->seed);
    s.chooser = chooser_from_name(o->chooser);
    const int threads = static_cast<int>(integer_flag("--threads", o->threads, 0, limits::kMaxThreads));
    if (!o->preset.empty()) {
      s = rally_preset_from_json(load_json_file(o->preset), "--opponent-preset " + o->preset, s);
    }
    s.opponent.model = opponent_model_from_name(o->opponent);
    const std::set<std::string> ours = {"rallies.csv", "summary.json"};
    check_replaceable_directory(
        o->out,
        [&](const std::filesystem::path& p) {
          const std::string n = p.filename().string();
          if (ours.count(n)) return true;
          for (const auto& f : ours) {
            if (is_temporary_of(n, f)) return true;
          }
          return false;
        },
        "--out");
    const SkillLibrary library = read_library(o->library);
    ThreadPool pool(threads > 0 ? static_cast<std::size_t>(threads)
                                : std::max<std::size_t>(1, std::thread::hardware_concurrency()));
    ProgressBar bar("rally", s.rallies, isatty(STDERR_FILENO));
    const RallyResult r = run_rallies(library, s, &pool, [&bar] { bar.tick(); });
    bar.finish();
    const nlohmann::json summary = rally_summary_json(r, library, s);
    write_directory_atomically(o->out, [&](const std::filesystem::path& staging) {
      write_file_atomically(staging / "rallies.csv", rally_log_csv(r));
      write_file_atomically(staging / "summary.json", summary.dump(1) + "\n");
    });
    const RallySummary& m = r.summary;
    std::cout << m.rallies << " rallies, " << chooser_name(s.chooser) << " against "
              << opponent_model_name(s.opponent.model) << ": on the table " << m.on_table << ", reached " << m.reached
              << ", won " << m.won << " (" << m.skills_on_table << " of " << m.skills << " skills land on the table, "
              << m.distinct_skills_played << " played)\nwrote " << o->out << "\n";
  });
}

}  // namespace es::app

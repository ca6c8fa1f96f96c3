// `empowered table`: runs every row of a table preset and prints the measured rows beside the
// paper's, as Markdown (stdout, DIR/table.md) and JSON (DIR/table.json). Each row's run
// directory is kept under DIR/rows/<label>/ for `empowered figures`.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/commands/commands.hpp"
#include "app/commands/flag_values.hpp"
#include "app/commands/progress_bar.hpp"
#include "engine/algorithms/algorithm_registry.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/core/limits.hpp"
#include "engine/learning/experiment.hpp"
#include "engine/learning/table_preset.hpp"

namespace es::app {
namespace {

struct PaperCell {
  bool present = false;
  double mean = 0, std = 0;
};

// TablePreset::parse has checked that every paper entry is [mean, std].
PaperCell paper_cell(const nlohmann::json& paper, const char* key) {
  PaperCell c;
  if (!paper.is_object() || !paper.contains(key)) return c;
  c.present = true;
  c.mean = paper[key][0].get<double>();
  c.std = paper[key][1].get<double>();
  return c;
}

std::string fmt(double mean, double std, int digits) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.*f ± %.*f", digits, mean, digits, std);
  return buf;
}

void list_rows(const TablePreset& table) {
  std::cout << (table.title.empty() ? table.path : table.title) << "\n";
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    std::cout << "  " << table.rows[i].label << "  " << table.rows[i].config.dump() << "\n";
  }
  std::cout << "base: " << table.base.dump() << "\n";
}

// What a table's output directory holds: table.md, table.json and rows/<folder>/ run directories
// (and their temporaries). Anything else is the user's, and the table is not written over it.
bool is_table_entry(const std::filesystem::path& entry) {
  namespace fs = std::filesystem;
  const std::string name = entry.filename().string();
  for (const char* f : {"table.md", "table.json"}) {
    if ((name == f && !fs::is_directory(entry)) || is_temporary_of(name, f)) return true;
  }
  if (name != "rows" || !fs::is_directory(entry)) return false;
  std::error_code ec;
  for (fs::directory_iterator row(entry, ec), end; !ec && row != end; row.increment(ec)) {
    if (!row->is_directory()) return false;
    for (fs::directory_iterator f(row->path(), ec); !ec && f != end; f.increment(ec)) {
      if (!is_run_directory_entry(f->path())) return false;
    }
  }
  return !ec;
}

}  // namespace

void add_table_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("table", "Run every row of a table preset (e.g. the paper's Table I) and compare");
  auto preset = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto threads = std::make_shared<std::string>();
  cmd->add_option("--preset", *preset, "table preset JSON (assets/presets/reacher_table1.json)")->required();
  cmd->add_option("--out", *out, "output directory (table.md, table.json, rows/<label>/)");
  cmd->add_option("--threads", *threads,
                  "worker threads, 1.." + std::to_string(limits::kMaxThreads) + " (default: the preset's)");
  auto list = std::make_shared<bool>(false);
  cmd->add_flag("--list", *list, "list the preset's rows (labels for `run --row`) and exit");
  cmd->callback([preset, out, threads, list] {
    const TablePreset table = TablePreset::load(*preset);
    if (*list) return list_rows(table);
    if (out->empty()) throw InputError("table: --out is required (the directory for table.md, table.json, rows/)");
    const int thread_flag =
        threads->empty() ? 0 : static_cast<int>(integer_flag("--threads", *threads, 1, limits::kMaxThreads));
    // Where the table goes is checked before the work: it is written as a whole at the end.
    check_replaceable_directory(*out, is_table_entry, "--out");

    struct Row {
      std::string label, folder;
      ExperimentConfig config;
      nlohmann::json paper;
    };
    std::vector<Row> rows;
    const ExperimentConfig base = ExperimentConfig::from_json(table.base, "table preset '" + *preset + "': base");
    for (std::size_t i = 0; i < table.rows.size(); ++i) {
      Row row{table.rows[i].label, table.rows[i].folder, table.row_config(i), table.rows[i].paper};
      if (thread_flag > 0) row.config.threads = thread_flag;
      rows.push_back(std::move(row));
    }

    long total = 0;
    for (const auto& r : rows) total += static_cast<long>(r.config.trials) * r.config.iterations;
    ProgressBar bar("table", total, isatty(STDERR_FILENO));
    std::vector<ExperimentConfig> configs;
    for (const auto& r : rows) configs.push_back(r.config);
    ExperimentHooks hooks;
    hooks.on_iteration = [&bar] { bar.tick(); };
    const int pool_threads = thread_flag > 0 ? thread_flag : base.threads;
    std::vector<std::string> names;
    for (const auto& r : rows) names.push_back("row '" + r.label + "'");
    const std::vector<ExperimentResult> results = run_experiments(configs, pool_threads, hooks, names);
    bar.finish();
    for (std::size_t i = 0; i < rows.size(); ++i) {
      for (const auto& w : warning_lines(warning_kinds(results[i]))) {
        std::cerr << "warning: " << names[i] << ": " << w << "\n";
      }
    }

    // The area ratio is against the first REPS row, for the paper's "220 times" claim; both are
    // geometric means across trials (see ExperimentResult::outcome_area_geomean).
    double reps_area = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (find_algorithm(rows[i].config.algorithm).area_baseline) {
        reps_area = results[i].outcome_area_geomean;
        break;
      }
    }
    std::ostringstream md;
    const std::string title = table.title.empty() ? std::string("Results") : table.title;
    md << "### " << title << "\n\n";
    // Rewards of order ten (table tennis) need more digits than rewards of order thousands.
    auto reward_digits = [](double x) { return std::abs(x) < 100 ? 2 : 1; };
    const std::string reward_header = "avg. reward";
    // A table of a task without a paper table (e.g. the puck) has no "paper" in any row: its
    // table has no (paper) columns rather than three columns of dashes.
    bool any_paper = false;
    for (const auto& r : rows) any_paper = any_paper || (r.paper.is_object() && !r.paper.empty());
    const std::string paper_col = any_paper ? " (paper) |" : "";
    const std::string paper_rule = any_paper ? "---|" : "";
    md << "| row | policy entropy |" << paper_col << " outcome entropy |" << paper_col << " " << reward_header << " |"
       << paper_col << " outcome area | area / REPS |\n";
    md << "|---|---|" << paper_rule << "---|" << paper_rule << "---|" << paper_rule << "---|---|\n";
    nlohmann::json tj = {{"title", title}, {"preset", *preset}, {"rows", nlohmann::json::array()}};
    const double wall = results.front().wall_seconds;  // the batch's
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& r = results[i];
      auto paper = [&](const char* k, int digits) {
        if (!any_paper) return std::string();
        const PaperCell c = paper_cell(rows[i].paper, k);
        return " " + (c.present ? fmt(c.mean, c.std, digits >= 0 ? digits : reward_digits(c.mean)) : std::string("–")) +
               " |";
      };
      const double ratio = reps_area > 0 ? r.outcome_area_geomean / reps_area : std::nan("");
      char area[64], ratio_s[64];
      std::snprintf(area, sizeof area, "%.3g", r.outcome_area_geomean);
      std::snprintf(ratio_s, sizeof ratio_s, "%.3g", ratio);
      md << "| " << rows[i].label << " | " << fmt(r.policy_entropy.mean, r.policy_entropy.std, 2) << " |"
         << paper("policy_entropy", 2) << " " << fmt(r.outcome_entropy.mean, r.outcome_entropy.std, 3) << " |"
         << paper("outcome_entropy", 3) << " " << fmt(r.reward.mean, r.reward.std, reward_digits(r.reward.mean)) << " |"
         << paper("reward", -1) << " " << area << " | " << ratio_s << " |\n";
      nlohmann::json row = summary_json(r);
      row["label"] = rows[i].label;
      if (!rows[i].paper.is_null()) row["paper"] = rows[i].paper;
      row["area_ratio_to_reps"] = std::isfinite(ratio) ? nlohmann::json(ratio) : nlohmann::json();
      tj["rows"].push_back(row);
    }
    md << "\n"
       << rows.front().config.trials << " trials × " << rows.front().config.iterations << " iterations × "
       << rows.front().config.samples
       << " samples per row; mean ± std across trials of the last iteration (outcome area: geometric mean); "
       << "wall time " << static_cast<int>(wall + 0.5) << " s on " << pool_threads << " threads.\n";
    tj["wall_seconds"] = wall;
    // The whole table at once: its rows, table.md and table.json come from one run, or all
    // from the one before (a kill at any point leaves no mix of the two).
    for (const auto& r : results) check_finite(r);
    write_directory_atomically(*out, [&](const std::filesystem::path& staging) {
      for (std::size_t i = 0; i < rows.size(); ++i) {
        const std::filesystem::path row_dir = staging / "rows" / rows[i].folder;
        std::filesystem::create_directories(row_dir);
        write_run_files(results[i], row_dir);
      }
      write_file_atomically(staging / "table.md", md.str());
      // The preset's path comes from the command line and need not be UTF-8.
      write_file_atomically(staging / "table.json",
                            tj.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    });
    std::cout << md.str();
  });
}

}  // namespace es::app

#pragma once
// Each subcommand of `empowered` lives in its own file and registers itself on the CLI11 app.
#include <CLI/CLI.hpp>

namespace es::app {
void add_run_command(CLI::App& app);
void add_table_command(CLI::App& app);
void add_bench_command(CLI::App& app);
}  // namespace es::app

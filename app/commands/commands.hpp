#pragma once
// Each subcommand of `empowered` lives in its own file and registers itself on the CLI11 app.
#include <CLI/CLI.hpp>

namespace es::app {
void add_run_command(CLI::App& app);
void add_table_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_export_command(CLI::App& app);   // export_command.cpp
void add_figures_command(CLI::App& app);  // figures_command.cpp
void add_gui_command(CLI::App& app);      // gui_command.cpp
void add_compare_command(CLI::App& app);  // compare_command.cpp
void add_sweep_command(CLI::App& app);    // sweep_command.cpp
void add_library_command(CLI::App& app);  // library_command.cpp
void add_select_command(CLI::App& app);   // select_command.cpp
void add_rally_command(CLI::App& app);    // rally_command.cpp
int run_default_gui();                    // the app with default settings (no arguments)
}  // namespace es::app

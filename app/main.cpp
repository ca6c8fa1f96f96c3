// empowered: the Empowered Skills Studio command line (and, with no arguments, the app).
//
// Exit codes (README, "Exit codes"): 0 success; 1 an internal or system error (a bug, a thread
// or a file the system refused, out of memory); 2 bad input (flags, presets, session files, run
// directories, output paths), found before the work where it can be; 3 a run whose numbers went
// non-finite (stopped at that iteration, nothing written).
#include <iostream>
#include <new>

#include "app/commands/commands.hpp"
#include "engine/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Empowered Skills Studio: policy search with an outcome-entropy bonus"};
  app.require_subcommand(0, 1);
  es::app::add_run_command(app);
  es::app::add_table_command(app);
  es::app::add_bench_command(app);
  es::app::add_export_command(app);
  es::app::add_figures_command(app);
  es::app::add_gui_command(app);
  es::app::add_compare_command(app);
  es::app::add_sweep_command(app);
  es::app::add_library_command(app);
  es::app::add_select_command(app);
  es::app::add_rally_command(app);
  try {
    app.parse(argc, argv);
    if (app.get_subcommands().empty()) return es::app::run_default_gui();
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command's own status (the window's)
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with status 0; every other flag error is bad input.
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  } catch (const es::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const es::NumericalError& e) {
    std::cerr << "error: the run went non-finite: " << e.what() << "\n";
    return 3;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

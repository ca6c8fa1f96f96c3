#include "app/commands/commands.hpp"
namespace es::app {
void add_bench_command(CLI::App&) {}
}
